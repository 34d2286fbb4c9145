#include "jobs/cli/seed_list.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace benthic {
namespace {

constexpr std::int64_t kMaxSeed = 4294967295;
constexpr std::size_t kMaxSeeds = 100000;

std::int64_t parse_seed(const std::string& part, const std::string& text) {
  std::int64_t value = -1;
  const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
  if (part.empty() || error != std::errc() || end != part.data() + part.size() || value < 0 ||
      value > kMaxSeed)
    throw std::invalid_argument("'" + part + "' in '" + text +
                                "' is not a seed (an integer from 0 to 4294967295)");
  return value;
}

}  // namespace

std::vector<std::int64_t> parse_seed_list(const std::string& text) {
  std::vector<std::int64_t> seeds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    const std::size_t dash = part.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(parse_seed(part, text));
    } else {
      const std::int64_t first = parse_seed(part.substr(0, dash), text);
      const std::int64_t last = parse_seed(part.substr(dash + 1), text);
      if (last < first)
        throw std::invalid_argument("the range '" + part + "' in '" + text +
                                    "' ends below its start");
      if (static_cast<std::size_t>(last - first) >= kMaxSeeds)
        throw std::invalid_argument("the range '" + part + "' holds more than 100000 seeds");
      for (std::int64_t s = first; s <= last; ++s) seeds.push_back(s);
    }
    if (seeds.size() > kMaxSeeds)
      throw std::invalid_argument("'" + text + "' lists more than 100000 seeds");
    start = comma + 1;
  }
  return seeds;
}

}  // namespace benthic
