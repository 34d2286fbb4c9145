// What differs between two jobs, key by key (resume's check, `benthic info`).
#pragma once

#include <string>
#include <vector>

#include "io/job/job_params.hpp"

namespace benthic {

// The keys ("evolution.population") whose values differ between two jobs, each with both
// values: "evolution.population: 6 -> 8".
std::vector<std::string> job_differences(const JobParams& before, const JobParams& after);

}  // namespace benthic
