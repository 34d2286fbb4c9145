// The candidate sources of nutrient sensing (SPEC.md §5.5), kept apart from the sum that
// NutrientField::sense reads like the SPEC, as absorption_candidates.hpp does for absorption (a
// LAMMPS pair style looping over a neighbour list built elsewhere). It splits the cells in the mud
// into groups of nearby cells and lists, for each group, the sources that may reach its box, in
// source order; every source it leaves out offers exactly 0 to every cell of the group. Nothing
// it does changes a result: it only decides which sources are worth summing.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "engine/core/vec.hpp"
#include "engine/world/nutrient_source.hpp"
#include "engine/world/source_index.hpp"

namespace benthic {

class SensingCandidates {
 public:
  // Consecutive cells sensed against one list of candidate sources.
  static constexpr std::size_t kGroup = 32;

  // The sources as the nutrient field derived them: place and, per source, the squared distance
  // beyond which it offers exactly 0 at kappa = 1 (negative: it offers nothing anywhere).
  struct Reach {
    std::span<const double> x, y, z, reach_sq;
  };

  // `reach` is R_t0: sources reaching no farther than kNearReach R_t0 are found through the
  // source index's buckets.
  explicit SensingCandidates(double reach);

  // The field now holds `count` sources, none derived yet: every kept list is forgotten.
  void resize(std::size_t count);
  // The places of the sources changed (or were set for the first time).
  void sources_moved(std::span<const NutrientSource> sources, std::span<const double> reach_sq);
  // Source i was derived again with reach `reach.reach_sq[i]`.
  void reach_changed(std::uint32_t i, const Reach& reach);

  // Calls visit(cells, candidates) for groups that together hold, once each, every cell of
  // `positions` that is not above `sense_below` (cells: indices into positions; candidates: the
  // sources that may reach the group's box, in source order). Few cells make one group in creation
  // order, whose candidates are kept from call to call while the cells stay inside a box around
  // them; more cells are grouped by a coarse cell of space.
  template <class Visit>
  void for_each_group(std::span<const Vec3> positions, double sense_below, const Reach& reach,
                      Visit&& visit);

  // The sources whose reach the box [lo, hi] is within, in source order (valid until the next
  // call).
  std::span<const std::uint32_t> near_box(const Vec3& lo, const Vec3& hi, const Reach& reach);

  // The index of the sources, for another index of the same sources to copy its buckets from.
  const SourceIndex& source_index() const { return index_; }

 private:
  // The side of the cells of space that order the sensing cells into groups (a speed knob only).
  static constexpr double kSenseCell = 64.0;
  // See the constructor.
  static constexpr double kNearReach = 1.5;
  // The margin around a single group's box within which its candidates are kept (a speed knob
  // only: a cell that moves out of it has its group's candidates collected again).
  static constexpr double kKeptMargin = 16.0;

  void collect(const Vec3& lo, const Vec3& hi, const Reach& reach, std::vector<std::uint32_t>& out);
  // The first kGroup + 1 cells in the mud, in creation order, and their box; whether they are
  // all of them (then they form a single group).
  bool gather_single_group(std::span<const Vec3> positions, double sense_below, Vec3& lo, Vec3& hi);
  // The kept candidates, collected again unless the box [lo, hi] lies inside theirs.
  std::span<const std::uint32_t> kept_for(const Vec3& lo, const Vec3& hi, const Reach& reach);
  // The cells in the mud ordered by a coarse cell of space.
  void order_by_place(std::span<const Vec3> positions, double sense_below);

  double near_reach_;                      // the source index's bucket side
  SourceIndex index_;                      // the sources that may reach a group's box
  std::vector<std::uint32_t> candidates_;  // sources that may reach the current group of cells
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order_;  // cells in the mud, by place
  std::vector<std::uint32_t> group_cells_;                      // the current group's cells
  // The single group's kept candidates: the sources within reach of the box [kept_lo_, kept_hi_]
  // (valid while kept_valid_), with kept_mark_[i] set for each of them.
  bool kept_valid_ = false;
  Vec3 kept_lo_ = Vec3::Zero(), kept_hi_ = Vec3::Zero();
  std::vector<std::uint32_t> kept_;
  std::vector<std::uint8_t> kept_mark_;
};

template <class Visit>
void SensingCandidates::for_each_group(std::span<const Vec3> positions, double sense_below,
                                       const Reach& reach, Visit&& visit) {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (gather_single_group(positions, sense_below, lo, hi) && lo.allFinite() && hi.allFinite()) {
    if (group_cells_.empty()) return;
    visit(std::span<const std::uint32_t>(group_cells_), kept_for(lo, hi, reach));
    return;
  }
  order_by_place(positions, sense_below);
  for (std::size_t first = 0; first < order_.size(); first += kGroup) {
    const std::size_t count = std::min(kGroup, order_.size() - first);
    group_cells_.clear();
    Vec3 group_lo = positions[order_[first].second], group_hi = group_lo;
    for (std::size_t g = first; g < first + count; ++g) {
      const Vec3& p = positions[order_[g].second];
      group_lo = group_lo.cwiseMin(p), group_hi = group_hi.cwiseMax(p);
      group_cells_.push_back(order_[g].second);
    }
    collect(group_lo, group_hi, reach, candidates_);
    visit(std::span<const std::uint32_t>(group_cells_),
          std::span<const std::uint32_t>(candidates_));
  }
}

// Defined here, inline: the nutrient field calls it for every source absorption drained, every
// step.
inline void SensingCandidates::reach_changed(std::uint32_t i, const Reach& reach) {
  index_.set_reach(i, reach.reach_sq[i]);
  // A source outside the kept candidates that now reaches their box makes them stale (one
  // inside them stays a candidate whatever its reach: the sums test every candidate exactly).
  if (kept_valid_ && !kept_mark_[i] &&
      !(box_distance_sq(kept_lo_, kept_hi_, reach.x[i], reach.y[i], reach.z[i]) >
        reach.reach_sq[i]))
    kept_valid_ = false;
}

}  // namespace benthic
