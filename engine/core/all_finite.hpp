// Whether every value of a span is finite, in a loop without a branch per value: for the checks
// that run over every cell at every step and (almost) never fail, which then look for the culprit
// of their message value by value.
#pragma once

#include <bit>
#include <cstdint>
#include <span>

namespace benthic {

inline bool all_finite(std::span<const double> values) {
  // A value is an infinity or a NaN when its exponent field is all ones, and then adding one to
  // that field carries into the sign bit: OR-ing (exponent + 1) over the span keeps that carry.
  constexpr std::uint64_t kExponent = 0x7ff0000000000000, kExponentOne = 0x0010000000000000;
  std::uint64_t carried = 0;
  // Unrolled: a span of whole GRN columns holds hundreds of values, and the loop's own
  // instructions cost as much as a vector of two.
#pragma GCC unroll 8
  for (const double v : values)
    carried |= (std::bit_cast<std::uint64_t>(v) & kExponent) + kExponentOne;
  return (carried >> 63) == 0;
}

}  // namespace benthic
