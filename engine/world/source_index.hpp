// Which nutrient sources may reach a box of cells, without testing all of them for every box.
// Sources never move, so they are placed once on a grid over (x, z) in buckets of a quarter of
// `near_reach`, each source in every bucket that holds a point within near_reach of it. A source
// whose reach (the squared distance beyond which it offers nothing, as its user computes it) is
// at most near_reach^2 can only reach a box within near_reach of it: it is found through the
// buckets the box overlaps. Sources that reach farther (drained ones: the zero distance grows as
// the content ratio falls), those whose reach is not a number and those without a finite place
// are "far" and visited for every box. The visit is in source order and covers every source that
// may reach the box (a superset): users still apply their exact test, so their results do not
// depend on the index.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/core/positive_part.hpp"
#include "engine/core/vec.hpp"
#include "engine/world/nutrient_source.hpp"

namespace benthic {

// The squared distance from the point (x, y, z) to the box [lo, hi] (0 inside). Written with
// two-argument max and positive_part (maxsd, no branch), not max({0, ...}), which loops over an
// initializer list; the same values for finite coordinates.
inline double box_distance_sq(const Vec3& lo, const Vec3& hi, double x, double y, double z) {
  const double gx = positive_part(std::max(lo.x() - x, x - hi.x()));
  const double gy = positive_part(std::max(lo.y() - y, y - hi.y()));
  const double gz = positive_part(std::max(lo.z() - z, z - hi.z()));
  return gx * gx + gy * gy + gz * gz;
}

class SourceIndex {
 public:
  // Buckets the sources by position, with reach2[k] the reach of source k (see set_reach).
  // Build again when a position changes (the users compare them bit for bit). The buckets of
  // `same_places` are copied when it was placed with the same near_reach from sources at the
  // same places (bit for bit): sensing and absorption index the same sources.
  void build(std::span<const NutrientSource> sources, double near_reach,
             std::span<const double> reach2, const SourceIndex* same_places = nullptr);

  // Source k offers nothing beyond the squared distance reach2 (NaN: unknown). Ignored for a
  // source the index was not built with (it is built again before it is used).
  void set_reach(std::uint32_t k, double reach2) {
    if (k / 64 >= far_.size()) return;
    const std::uint64_t bit = std::uint64_t{1} << (k % 64);
    if (reach2 <= near_reach2_)
      far_[k / 64] &= ~bit;
    else
      far_[k / 64] |= bit;
  }

  // Calls visit(k), k increasing, for every source that may reach the box [lo, hi] (and some
  // that do not).
  template <class F>
  void for_each_candidate(const Vec3& lo, const Vec3& hi, F&& visit);

 private:
  // The buckets, every source far.
  void place(std::span<const NutrientSource> sources, double near_reach);
  // Whether place(sources, near_reach) would give the buckets this index has.
  bool placed_as(std::span<const NutrientSource> sources, double near_reach) const;
  void gather(const Vec3& lo, const Vec3& hi);

  double origin_x_ = 0, origin_z_ = 0, inverse_side_ = 1, near_reach2_ = 0;
  std::int64_t nx_ = 1, nz_ = 1;
  std::size_t words_ = 0;                // 64-bit words per source set
  std::vector<std::uint64_t> bucket_;    // the sources of each bucket, nx_ * nz_ sets
  std::vector<std::uint64_t> far_;       // the far sources
  std::vector<std::uint64_t> homeless_;  // sources without a finite place
  std::vector<std::uint64_t> gathered_;
  // What the buckets were placed from: near_reach and each source's (x, z).
  double placed_near_reach_ = 0;
  std::vector<double> placed_xz_;
};

template <class F>
void SourceIndex::for_each_candidate(const Vec3& lo, const Vec3& hi, F&& visit) {
  gather(lo, hi);
  for (std::size_t w = 0; w < words_; ++w)
    for (std::uint64_t bits = gathered_[w]; bits != 0; bits &= bits - 1)
      visit(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
}

}  // namespace benthic
