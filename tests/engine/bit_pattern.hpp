// A double's bit pattern, for tests that compare results to the bit (== takes -0 for +0 and
// never NaN for NaN), and its text for failure messages.
#pragma once

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

namespace benthic {

inline std::uint64_t bits(double v) {
  return std::bit_cast<std::uint64_t>(v);
}

inline std::string describe(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "0x%016llx (%.17g)", static_cast<unsigned long long>(bits(v)),
                v);
  return text;
}

}  // namespace benthic
