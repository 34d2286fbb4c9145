// A list of seeds written as on the command line: "1-10", "3", "1,4,9", "0-4,10-12".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace benthic {

// The seeds in the order written, ranges expanded (both ends included). Throws
// std::invalid_argument naming the part that is not a seed or range of seeds in [0, 2^32 - 1], a
// range whose end is below its start, or a list of more than 100,000 seeds.
std::vector<std::int64_t> parse_seed_list(const std::string& text);

}  // namespace benthic
