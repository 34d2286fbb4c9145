// Whether two doubles have the same bit pattern: what a cache of values derived from them must
// compare (== would take +0 for -0, and never NaN for NaN).
#pragma once

#include <bit>
#include <cstdint>

namespace benthic {

inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace benthic
