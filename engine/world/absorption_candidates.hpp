// The candidate sources of nutrient absorption (SPEC.md §4), kept apart from the rule that loops
// over them (engine/world/energy.cpp), as a LAMMPS pair style loops over a neighbour list built
// elsewhere. For each group of consecutive cells it lists, in source order, every source that may
// offer nutrient to one of them (and some that do not: the rule still applies its exact test), and
// per source it keeps, as cells drain it, the bounds with which the rule skips a source at once.
// Nothing it does changes a result: it only decides which sources are worth testing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "engine/core/same_bits.hpp"
#include "engine/core/vec.hpp"
#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/world/cell_biology.hpp"
#include "engine/world/nutrient_source.hpp"
#include "engine/world/nutrient_sources.hpp"
#include "engine/world/source_index.hpp"

namespace benthic {

// What changed the sources since the last call of absorb_energy with the same candidates.
enum class SourceChanges {
  unknown,          // anything: every source is compared with what the candidates derived it from
  only_absorption,  // nothing but that call (whose drains the candidates followed): none compared
};

class AbsorptionCandidates {
 public:
  // Consecutive cells share one list of candidates.
  static constexpr std::size_t kGroup = 32;

  // Per source, what the rule reads of it besides the source itself; plain pointers into the
  // candidates' arrays, valid until the next prepare().
  struct Bounds {
    const double* peak;   // C_t r, the largest offer of source k (+inf where not used)
    const double* ratio;  // r = C_t / C_t0
    double reach2;        // R_t0^2
    double inverse;       // 1 / R_t0^e
    int exponent;         // e

    // Whether source s (number k) surely offers at most `level` to a cell at `at`: its peak is at
    // or below the level (rounding is monotonic), it has no content, or `at` is out of its reach
    // ((d / R)^e r >= 1, tested on squares with a margin so that borderline cases still go
    // through the exact formula). These tests only skip, so their order does not matter.
    bool offers_at_most(std::uint32_t k, const NutrientSource& s, double level,
                        const Vec3& at) const {
      if (peak[k] <= level) return true;  // most candidates end here, so this test comes first
      if (s.content <= 0) return true;
      const double rk = ratio[k];
      const double d2 = (s.position - at).squaredNorm();
      const double scaled = exponent == 1 ? d2 * rk * rk : d2 * rk;
      return scaled >= reach2 * (1.0 + 1e-9);
    }
    // A_s(at, 1) of source k (available_nutrient, with its cached ratio), for `at` below
    // sense_below and a source with content.
    double available(std::uint32_t k, const NutrientSource& s, const Vec3& at,
                     const NutrientParams& params) const {
      if (!(s.content > 0 && s.initial > 0)) return 0.0;
      const double d2 = nutrient_distance_sq(s.position.x(), s.position.y(), s.position.z(), at);
      if (exponent == 1) return nutrient_offer<1>(d2, s.content, ratio[k], inverse, 1.0);
      if (exponent == 2) return nutrient_offer<2>(d2, s.content, ratio[k], inverse, 1.0);
      return available_nutrient(params, s, at, 1.0);  // throws
    }
  };

  // Brings the per-source values up to date with `sources` before a call of absorb_energy
  // (`same_places`: an index of the same sources to copy buckets from, or null).
  [[gnu::always_inline]] Bounds prepare(const WorldParams& params,
                                        std::span<const NutrientSource> sources,
                                        SourceChanges changes, const SourceIndex* same_places);
  // The candidates of the cells [first, last): sources that may reach the box of those of them in
  // the mud, with the contents as the earlier groups left them, and that offer more than the
  // lowest nutrient level among them.
  [[gnu::always_inline]] std::span<const std::uint32_t> of_group(
      const CellStore& cells, const CellBiology& bio, std::span<const NutrientSource> sources,
      std::size_t first, std::size_t last);
  // Source k was drained to `s`: its bounds follow, and it joins drained().
  void source_drained(std::uint32_t k, const NutrientSource& s);
  // The sources drained since prepare(), each once, in the order of their first draining.
  std::span<const std::uint32_t> drained() const { return drained_; }

 private:
  // The margin around a single group's box within which the sources that may reach it are kept
  // (a speed knob only).
  static constexpr double kKeptMargin = 16.0;
  // Sources that reach no farther than this many R_t0 are found through the source index's
  // buckets; the others (drained far below their initial content) are visited for every group.
  static constexpr double kNearReach = 1.5;

  static double box_reach_limit(double rk, double reach2, bool reach_exponent_one);
  static bool may_reach(const Vec3& at, const Vec3& lo, const Vec3& hi, double limit);
  void refresh(std::uint32_t k, const NutrientSource& s);

  std::vector<std::uint32_t> candidates_;
  std::vector<double> ratio_, peak_, limit_;  // per source; limit_: see box_reach_limit
  // What they were derived from: the sources as they were, and the reach.
  std::vector<NutrientSource> derived_from_;
  double reach2_ = 0, inverse_ = 0;
  bool reach_exponent_one_ = false;
  double sense_below_ = 0;
  SourceIndex index_;  // the sources that may reach a group's box
  std::vector<std::uint32_t> drained_;
  std::vector<std::uint8_t> drained_mark_;  // per source: in drained_
  // When all cells form one group: the sources that may reach the box [kept_lo_, kept_hi_] around
  // it (valid while kept_valid_), with kept_mark_ per source, from which its candidates are taken
  // while its box stays inside.
  bool kept_valid_ = false;
  Vec3 kept_lo_ = Vec3::Zero(), kept_hi_ = Vec3::Zero();
  std::vector<std::uint32_t> kept_;
  std::vector<std::uint8_t> kept_mark_;
};

// Defined here, inline: absorption calls them in its loops, where calls were measured to cost
// about 1.5 % of a one-cell organism's step.

// The squared distance from a box beyond which a source offers nothing, with a wide margin (1e-3
// relative, against the 1e-9 of the per-cell cutoff), so that every cell in a box farther away
// fails that cutoff too: infinite (every box is within reach) when there is no zero distance to
// rely on. rk = C_t / C_t0 as the per-cell cutoff computes it.
inline double AbsorptionCandidates::box_reach_limit(double rk, double reach2,
                                                    bool reach_exponent_one) {
  if (!(rk > 0)) return std::numeric_limits<double>::infinity();
  // The squared zero distance: d^2 rk^2 = R^2 (exponent 1) or d^2 rk = R^2 (exponent 2).
  const double zero_d2 = reach_exponent_one ? reach2 / (rk * rk) : reach2 / rk;
  return zero_d2 * 1.001 + 1.0;
}

// Whether a source at `at` may offer nutrient anywhere in the box [lo, hi] (`limit` from
// box_reach_limit). Rounding is monotonic, so no cell's squared distance to the source is below
// the box's.
inline bool AbsorptionCandidates::may_reach(const Vec3& at, const Vec3& lo, const Vec3& hi,
                                            double limit) {
  return !(box_distance_sq(lo, hi, at.x(), at.y(), at.z()) > limit);  // NaN: a candidate
}

inline void AbsorptionCandidates::refresh(std::uint32_t k, const NutrientSource& s) {
  ratio_[k] = s.content / s.initial;
  // The largest offer C_t r, or +inf where that bound is not used.
  peak_[k] = inverse_ > 0 && s.initial > 0 ? s.content * ratio_[k]
                                           : std::numeric_limits<double>::infinity();
  limit_[k] = box_reach_limit(ratio_[k], reach2_, reach_exponent_one_);
  derived_from_[k] = s;
  index_.set_reach(k, limit_[k]);
  // A source outside the kept sources that may now reach their box makes them stale.
  if (kept_valid_ && !kept_mark_[k] && may_reach(s.position, kept_lo_, kept_hi_, limit_[k]))
    kept_valid_ = false;
}

inline void AbsorptionCandidates::source_drained(std::uint32_t k, const NutrientSource& s) {
  refresh(k, s);
  if (!drained_mark_[k]) drained_mark_[k] = 1, drained_.push_back(k);
}

inline AbsorptionCandidates::Bounds AbsorptionCandidates::prepare(
    const WorldParams& params, std::span<const NutrientSource> sources, SourceChanges changes,
    const SourceIndex* same_places) {
  const bool reach_exponent_one = params.nutrient.reach_exponent == 1;
  const double reach2 = params.nutrient.reach * params.nutrient.reach;
  // 1 / R_t0^e, as available_nutrient computes it.
  const double reach_power = reach_exponent_one ? params.nutrient.reach : reach2;
  const double inverse = 1.0 / reach_power;
  const bool same_world = same_bits(reach2_, reach2) && same_bits(inverse_, inverse) &&
                          reach_exponent_one_ == reach_exponent_one;
  ratio_.resize(sources.size());
  peak_.resize(sources.size());
  limit_.resize(sources.size());
  reach2_ = reach2;
  inverse_ = inverse;
  reach_exponent_one_ = reach_exponent_one;
  sense_below_ = params.nutrient.sense_below;
  for (const std::uint32_t k : drained_) drained_mark_[k] = 0;
  drained_.clear();
  const bool same_sources = derived_from_.size() == sources.size();
  if (!same_world || !same_sources) {
    kept_valid_ = false;
    kept_.clear();
    kept_mark_.assign(sources.size(), 0);
    drained_mark_.assign(sources.size(), 0);
  }
  // Sources that only the last call changed are as it derived them: nothing to compare.
  if (!(changes == SourceChanges::only_absorption && same_world && same_sources) &&
      derive_changed_sources(sources, derived_from_, !same_world,
                             [&](std::uint32_t k) { refresh(k, sources[k]); })) {
    index_.build(sources, kNearReach * params.nutrient.reach, limit_, same_places);
    kept_valid_ = false;
  }
  return {peak_.data(), ratio_.data(), reach2, inverse, params.nutrient.reach_exponent};
}

inline std::span<const std::uint32_t> AbsorptionCandidates::of_group(
    const CellStore& cells, const CellBiology& bio, std::span<const NutrientSource> sources,
    std::size_t first, std::size_t last) {
  // Only candidates are drained within the group, so every other source still offers nothing to
  // any of its cells. The lowest nutrient level among them, too: within a call peaks only fall
  // and levels only rise, so a source whose peak is at or below it is skipped by every cell of
  // the group (-inf when a level is NaN, which the per-cell test never skips on).
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  bool any = false;
  double lowest_level = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i < last; ++i) {
    const Vec3& at = cells.position[i];
    if (at.y() > sense_below_) continue;
    lo = any ? Vec3(lo.cwiseMin(at)) : at;
    hi = any ? Vec3(hi.cwiseMax(at)) : at;
    any = true;
    const double level = bio.nutrient[i];
    lowest_level = std::isnan(level) ? -std::numeric_limits<double>::infinity()
                                     : std::min(lowest_level, level);
  }
  candidates_.clear();
  if (!any) return candidates_;
  const bool finite_box = lo.allFinite() && hi.allFinite();
  const auto consider = [&](std::uint32_t k) {
    const NutrientSource& s = sources[k];
    if (s.content <= 0 || peak_[k] <= lowest_level) return;  // skipped by every cell below
    if (!finite_box || may_reach(s.position, lo, hi, limit_[k])) candidates_.push_back(k);
  };
  if (finite_box && cells.size() <= kGroup) {
    // One group: its candidates come from the kept sources while its box lies inside theirs.
    // Every source that may reach the group's box may reach theirs (rounding is monotonic), so
    // it is among them, and the candidates are the same list.
    const bool inside =
        (kept_lo_.array() <= lo.array()).all() && (hi.array() <= kept_hi_.array()).all();
    if (!kept_valid_ || !inside) {
      for (const std::uint32_t k : kept_) kept_mark_[k] = 0;
      kept_.clear();
      const Vec3 margin = Vec3::Constant(kKeptMargin);
      kept_lo_ = lo - margin, kept_hi_ = hi + margin;
      index_.for_each_candidate(kept_lo_, kept_hi_, [&](std::uint32_t k) {
        if (may_reach(sources[k].position, kept_lo_, kept_hi_, limit_[k]))
          kept_.push_back(k), kept_mark_[k] = 1;
      });
      kept_valid_ = true;
    }
    for (const std::uint32_t k : kept_) consider(k);
  } else if (finite_box) {
    index_.for_each_candidate(lo, hi, consider);
  } else {
    for (std::uint32_t k = 0; k < sources.size(); ++k) consider(k);
  }
  return candidates_;
}

}  // namespace benthic
