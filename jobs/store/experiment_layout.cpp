#include "jobs/store/experiment_layout.hpp"

#include <cstdio>

namespace benthic {

std::filesystem::path ExperimentLayout::trajectory_file(const RunSpec& run, int generation) const {
  char name[32];
  std::snprintf(name, sizeof name, "gen-%05d.h5", generation);
  return trajectory_directory(run) / name;
}

std::filesystem::path default_output_directory(const JobParams& job) {
  return std::filesystem::path("results") / job.experiment.name;
}

bool trajectory_due(int generation, const JobParams& job) {
  const int every = job.output.trajectory_every;
  if (every <= 0) return false;
  return generation % every == 0 || generation == job.evo.evolution.generations - 1;
}

}  // namespace benthic
