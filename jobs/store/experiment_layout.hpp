// The paths of an experiment directory's files, and which generations have trajectories.
#pragma once

#include <filesystem>
#include <string>

#include "evo/run.hpp"
#include "io/job/job_params.hpp"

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

}  // namespace benthic
