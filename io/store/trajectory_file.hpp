// Trajectories: the frames of one organism's development, re-simulated from its genome (DESIGN.md,
// "Store seeds, replay for trajectories"; jobs/store/trajectory_recording.hpp runs the engine), in
// `OUT.h5` with an XDMF file `OUT.xmf` beside it that ParaView opens (a Temporal Collection of
// Uniform grids, one per frame, Polyvertex topology with explicit connectivity, XYZ geometry, node
// attributes).
//
//   /frames/000042/   id, parent (-1 for the seed), position (n x 3), radius, light, nutrient,
//                     state (0 quiescent, 1 growing), connectivity (0 .. n-1, for XDMF);
//                     attributes step, clock, cells
//   /index/           step, clock, cells: one row per frame
//   /job, /genome     the job (job_to_json; its world sections) and the genome (genome_to_json)
//                     as JSON text, which is all a replay needs
//
// Frames without cells (an organism that died out) are stored but left out of the XDMF, whose
// readers reject empty grids.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"
#include "engine/world/recorder.hpp"
#include "evo/individual.hpp"

namespace benthic {

inline constexpr const char* kTrajectorySchema = "benthic-trajectory";
inline constexpr int kTrajectorySchemaVersion = 1;

// What a trajectory is of.
struct TrajectoryInfo {
  std::string job_json;     // job_to_json of the job
  std::string genome_json;  // genome_to_json of the genome
  std::string run;          // the run's name ("" outside a run)
  int generation = -1;      // -1 outside a run
  GenomeId genome = kNoGenome;
  double survival = 0;  // the stored evaluation's survival
  std::string program_version;
  friend bool operator==(const TrajectoryInfo&, const TrajectoryInfo&) = default;
};

// A trajectory to record: the genome to simulate again in the job's world, where its files go,
// what it is of. What the farm's trajectory message carries.
struct TrajectoryTask {
  std::string path;  // the .h5 file; the .xmf goes beside it
  int interval = 1;  // a frame every `interval` steps
  TrajectoryInfo info;
  Genome genome;
};

// OUT.xmf beside OUT.h5.
std::filesystem::path xdmf_path(const std::filesystem::path& h5_path);

// A Recorder that writes the frames it receives. The files appear under their names only when
// finish() succeeds (both are written under temporary names first); a writer destroyed before
// finish() removes what it wrote.
class TrajectoryWriter final : public Recorder {
 public:
  TrajectoryWriter(std::filesystem::path path, int interval, const TrajectoryInfo& info);
  ~TrajectoryWriter() override;
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  int interval() const override { return interval_; }
  void record(const Frame& frame) override;
  // Writes the frame index, closes the file, writes the XDMF and moves both into place.
  void finish();

 private:
  struct Open;
  std::filesystem::path path_;
  int interval_;
  std::unique_ptr<Open> open_;  // the file being written; null once finished
  std::vector<std::int32_t> steps_;
  std::vector<double> clocks_;
  std::vector<std::int32_t> cells_;
};

// One frame as stored.
struct TrajectoryFrame {
  int step = 0;
  double clock = 0;
  std::vector<std::int32_t> id, parent;
  std::vector<double> position;  // n x 3, row-major
  std::vector<double> radius, light, nutrient;
  std::vector<std::uint8_t> state;
};

struct Trajectory {
  TrajectoryInfo info;
  int interval = 0;
  std::vector<TrajectoryFrame> frames;
};

// StoreError naming the file when it is not a whole trajectory file.
Trajectory read_trajectory(const std::filesystem::path& path);

// The XDMF text of a trajectory whose HDF5 file is `h5_name` (as the XDMF names it: beside it),
// frames given by their steps, clocks and cell counts.
std::string trajectory_xdmf(const std::string& h5_name, const std::vector<std::int32_t>& steps,
                            const std::vector<double>& clocks,
                            const std::vector<std::int32_t>& cells);

// Replaces the job a trajectory file stores, when it differs (resume's changed
// evolution.generations).
void replace_trajectory_job(const std::filesystem::path& path, const std::string& job_json);

}  // namespace benthic
