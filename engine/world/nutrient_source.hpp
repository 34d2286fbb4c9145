// One nutrient source in the ground (SPEC.md §2.2): where it is, what it holds, what it held.
#pragma once

#include <cstring>

#include "engine/core/vec.hpp"

namespace benthic {

struct NutrientSource {
  Vec3 position;
  double content;  // C_t, drained by absorption
  double initial;  // C_t0
};

// Whether two sources are the same to the bit (caches of values derived from a source compare
// this; == on doubles would take +0 for -0 and never NaN for NaN). Five doubles, no padding.
inline bool same_source(const NutrientSource& a, const NutrientSource& b) {
  static_assert(sizeof(NutrientSource) == 5 * sizeof(double));
  return std::memcmp(&a, &b, sizeof(NutrientSource)) == 0;
}
// Whether they are at the same place, to the bit.
inline bool same_place(const NutrientSource& a, const NutrientSource& b) {
  return std::memcmp(a.position.data(), b.position.data(), 3 * sizeof(double)) == 0;
}

}  // namespace benthic
