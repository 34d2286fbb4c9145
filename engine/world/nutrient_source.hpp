// One nutrient source in the ground (SPEC.md §2.2): where it is, what it holds, what it held.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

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

// For a cache of values derived from sources: calls derive(k) for every source that differs, to
// the bit, from the one `seen` holds for it (for every source when `all`, or when their number
// changed), after recording it in `seen`. Returns whether a source was added or moved, so that
// an index over their places must be built again.
// Sources are compared a block at a time first (one memcmp of 32 sources, 1280 bytes; 8 and 64
// were slower): in a step only the few sources that cells drained differ, and comparing them
// one by one was a third of a small organism's step.
template <class Derive>
bool derive_changed_sources(std::span<const NutrientSource> sources,
                            std::vector<NutrientSource>& seen, bool all, Derive&& derive) {
  constexpr std::size_t kBlock = 32;
  const std::size_t n = sources.size();
  all = all || seen.size() != n;
  bool moved = all;
  seen.resize(n);
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t last = std::min(n, first + kBlock);
    if (!all &&
        std::memcmp(&seen[first], &sources[first], (last - first) * sizeof(NutrientSource)) == 0)
      continue;
    for (std::size_t k = first; k < last; ++k) {
      if (!all) {
        if (same_source(seen[k], sources[k])) continue;
        moved = moved || !same_place(seen[k], sources[k]);
      }
      seen[k] = sources[k];
      derive(static_cast<std::uint32_t>(k));
    }
  }
  return moved;
}

}  // namespace benthic
