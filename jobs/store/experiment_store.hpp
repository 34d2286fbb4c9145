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

#include <chrono>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "evo/run.hpp"
#include "io/h5/provenance.hpp"
#include "io/job/job_params.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/run_file.hpp"
#include "jobs/store/directory_lock.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/store/experiment_layout.hpp"

namespace benthic {

// The header of a run's file: its identity, the job as stored (`job_json`), who made it.
RunFileHeader run_file_header(const RunSpec& spec, const JobParams& job,
                              const std::string& job_json, const h5::Provenance& provenance);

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

}  // namespace benthic
