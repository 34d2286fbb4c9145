#include "jobs/store/experiment.hpp"

namespace benthic {

std::vector<RunSpec> expand_runs(const ExperimentParams& experiment) {
  std::vector<RunSpec> runs;
  for (const std::string& condition : experiment.conditions)
    for (int r = 0; r < experiment.runs_per_condition; ++r)
      runs.push_back(
          {runs.size(), condition, static_cast<std::uint64_t>(experiment.first_seed + r)});
  return runs;
}

}  // namespace benthic
