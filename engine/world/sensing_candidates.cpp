#include "engine/world/sensing_candidates.hpp"

#include <algorithm>
#include <cmath>

namespace benthic {

SensingCandidates::SensingCandidates(double reach) : near_reach_(kNearReach * reach) {}

void SensingCandidates::resize(std::size_t count) {
  kept_valid_ = false;
  kept_.clear();
  kept_mark_.assign(count, 0);
}

void SensingCandidates::sources_moved(std::span<const NutrientSource> sources,
                                      std::span<const double> reach_sq) {
  index_.build(sources, near_reach_, reach_sq);
  kept_valid_ = false;
}

void SensingCandidates::collect(const Vec3& lo, const Vec3& hi, const Reach& reach,
                                std::vector<std::uint32_t>& out) {
  out.clear();
  index_.for_each_candidate(lo, hi, [&](std::uint32_t i) {
    if (box_distance_sq(lo, hi, reach.x[i], reach.y[i], reach.z[i]) <= reach.reach_sq[i])
      out.push_back(i);
  });
}

std::span<const std::uint32_t> SensingCandidates::near_box(const Vec3& lo, const Vec3& hi,
                                                           const Reach& reach) {
  collect(lo, hi, reach, candidates_);
  return candidates_;
}

bool SensingCandidates::gather_single_group(std::span<const Vec3> positions, double sense_below,
                                            Vec3& lo, Vec3& hi) {
  group_cells_.clear();
  bool single = true;
  for (std::size_t i = 0; i < positions.size() && single; ++i) {
    const Vec3& p = positions[i];
    if (p.y() > sense_below) continue;
    lo = group_cells_.empty() ? p : Vec3(lo.cwiseMin(p));
    hi = group_cells_.empty() ? p : Vec3(hi.cwiseMax(p));
    group_cells_.push_back(static_cast<std::uint32_t>(i));
    single = group_cells_.size() <= kGroup;
  }
  return single;
}

std::span<const std::uint32_t> SensingCandidates::kept_for(const Vec3& lo, const Vec3& hi,
                                                           const Reach& reach) {
  // The kept candidates serve while the group's box lies inside theirs: every source that
  // reaches the group's box reaches theirs (rounding is monotonic), so it is among them.
  const bool inside =
      (kept_lo_.array() <= lo.array()).all() && (hi.array() <= kept_hi_.array()).all();
  if (!kept_valid_ || !inside) {
    for (const std::uint32_t k : kept_) kept_mark_[k] = 0;
    const Vec3 margin = Vec3::Constant(kKeptMargin);
    kept_lo_ = lo - margin, kept_hi_ = hi + margin;
    collect(kept_lo_, kept_hi_, reach, kept_);
    for (const std::uint32_t k : kept_) kept_mark_[k] = 1;
    kept_valid_ = true;
  }
  return kept_;
}

void SensingCandidates::order_by_place(std::span<const Vec3> positions, double sense_below) {
  order_.clear();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    if (p.y() > sense_below) continue;
    // The key only orders the cells (any order gives the same sums): 21 bits per axis of
    // floor(p / kSenseCell), wrapped; non-finite positions get whatever key the cast gives.
    std::uint64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double c = p[axis] / kSenseCell;
      const std::int64_t cell =
          std::isfinite(c) && std::abs(c) < 1e15 ? static_cast<std::int64_t>(std::floor(c)) : 0;
      key = (key << 21) | (static_cast<std::uint64_t>(cell) & ((1u << 21) - 1));
    }
    order_.emplace_back(key, static_cast<std::uint32_t>(i));
  }
  std::sort(order_.begin(), order_.end());
}

}  // namespace benthic
