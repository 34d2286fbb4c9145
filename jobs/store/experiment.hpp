// A job's experiment as runs: conditions x seeds, each driven by evo's ExperimentDriver.
#pragma once

#include <vector>

#include "evo/experiment_driver.hpp"
#include "evo/run.hpp"
#include "io/job/job_params.hpp"

namespace benthic {

// Runs in order: condition by condition as the job lists them, seeds first_seed, first_seed + 1..
std::vector<RunSpec> expand_runs(const ExperimentParams& experiment);

}  // namespace benthic
