// An experiment's output directory, written while the driver runs (DESIGN.md, "HDF5"):
//
//   DIR/experiment.h5                     the job, who made it, the table of runs
//   DIR/runs/<condition>-<seed>.h5        per generation: population, genomes, statistics, archive
//                                        (+ .mirror, a second copy while the run is not finished)
//   DIR/checkpoints/<run>/gen-NNNNN.ckpt.h5   the newest output.checkpoints_kept per run
//   DIR/trajectories/<run>/gen-NNNNN.h5 + .xmf   the best genome of every
//                                        output.trajectory_every-th generation and of the last
//   DIR/status.json                       progress: runs done, generations per run, state
//   DIR/events.jsonl                      one line per generation, start, stop... (appended)
//
// ExperimentStore observes the ExperimentDriver: a scored generation is appended to its run file
// (ChampionTrajectories, another observer, has its champion's trajectory recorded when due); an
// advanced run is checkpointed, then experiment.h5 and status.json are rewritten. Resuming
// (ExperimentStore::resume) repairs run files a kill damaged from their mirrors (MirroredRunFile),
// continues from the newest valid checkpoints and truncates each run file to its checkpoint's
// generation, so that a job killed at any instant and resumed writes what an uninterrupted job
// would have written (timings, host names and creation times aside). A run whose files are beyond
// repair starts over from generation 0, which reproduces it, since a run is a pure function of its
// job. docs/hdf5-schema.md describes every file.
#pragma once

#include <mpi.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "evo/run.hpp"
#include "io/experiment_file.hpp"
#include "io/h5/provenance.hpp"
#include "io/job_params.hpp"
#include "jobs/console_options.hpp"
#include "jobs/experiment.hpp"

namespace benthic {

// Where each file of an experiment directory lives.
struct ExperimentLayout {
  std::filesystem::path directory;

  std::filesystem::path experiment_file() const { return directory / "experiment.h5"; }
  std::filesystem::path status_file() const { return directory / "status.json"; }
  std::filesystem::path events_file() const { return directory / "events.jsonl"; }
  std::filesystem::path lock_file() const { return directory / ".benthic.lock"; }
  // runs/<name>.h5, as experiment.h5 lists it (relative to the directory).
  static std::string run_file_name(const RunSpec& run) { return "runs/" + run.name() + ".h5"; }
  std::filesystem::path run_file(const RunSpec& run) const {
    return directory / run_file_name(run);
  }
  std::filesystem::path checkpoint_directory(const RunSpec& run) const {
    return directory / "checkpoints" / run.name();
  }
  std::filesystem::path trajectory_directory(const RunSpec& run) const {
    return directory / "trajectories" / run.name();
  }
  std::filesystem::path trajectory_file(const RunSpec& run, int generation) const;
};

// Where `benthic run` writes when no --out is given: results/<experiment.name>.
std::filesystem::path default_output_directory(const JobParams& job);

// True when the best genome of `generation` is replayed into a trajectory.
bool trajectory_due(int generation, const JobParams& job);

// The keys ("evolution.population") whose values differ between two jobs, each with both
// values: "evolution.population: 6 -> 8".
std::vector<std::string> job_differences(const JobParams& before, const JobParams& after);

// An exclusive lock on an experiment directory, held while a process writes it (flock: released
// by the kernel when the process dies, kill -9 included).
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& lock_file);
  ~DirectoryLock();
  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&&) = delete;
  DirectoryLock(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

class ExperimentStore;

// What resume found: the store to continue writing, the job (with its --set changes), the runs
// at their checkpoints, and notes for the user (a changed number of generations, damaged
// checkpoints skipped, runs started over).
struct ResumedExperiment;

class ExperimentStore final : public ExperimentObserver {
 public:
  // A new experiment in `directory`. Refuses a directory that already holds one
  // (experiment.h5), saying to use `benthic resume`, unless `force`, which first deletes the
  // previous experiment's files.
  static ExperimentStore create(const std::filesystem::path& directory, const JobParams& job,
                                const h5::Provenance& provenance, bool force);
  // Continues the experiment in `directory` with its stored job changed by `overrides` (only
  // evolution.generations may change).
  static ResumedExperiment resume(const std::filesystem::path& directory,
                                  const std::vector<std::string>& overrides,
                                  const h5::Provenance& provenance);

  void generation_scored(const Run& run, const GenerationStats& stats) override;
  void run_advanced(const Run& run) override;
  // After the driver returned: the runs that are not finished are marked stopped.
  void close();

  const ExperimentLayout& layout() const { return layout_; }
  const ExperimentRecord& record() const { return record_; }
  const std::string& program_version() const { return program_version_; }
  // Where the results are and how to inspect them, for the end of `benthic run`.
  std::string summary() const;

 private:
  ExperimentStore(ExperimentLayout layout, DirectoryLock lock, JobParams job,
                  ExperimentRecord record, std::string program_version);
  void write_status(const std::string& state) const;

  ExperimentLayout layout_;
  DirectoryLock lock_;
  JobParams job_;
  ExperimentRecord record_;
  std::string program_version_;
  std::vector<std::chrono::steady_clock::time_point> last_generation_;  // per run, for wall times
};

struct ResumedExperiment {
  ExperimentStore store;
  JobParams job;
  std::vector<Run> runs;
  std::vector<std::string> notes;
  bool all_finished = false;
};

// How a session began: a new experiment (`benthic run`) or a continued one (`benthic resume`).
enum class SessionStart { started, resumed };

// Evolves `runs` to the end of the job, or until a stop signal (SIGTERM, SIGUSR1, SIGINT),
// storing everything in `store`, following it in events.jsonl and status.json
// (jobs/experiment_monitor.hpp) and printing progress on `out` as `console` asks; the
// evaluations go to the MPI farm on `farm` (this process its rank 0) when it has workers, else
// run in this process. Returns true when every run finished.
bool evolve_and_store(std::vector<Run> runs, const JobParams& job, ExperimentStore& store,
                      std::optional<MPI_Comm> farm, SessionStart start,
                      const ConsoleOptions& console, std::ostream& out);

}  // namespace benthic
