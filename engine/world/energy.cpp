#include "engine/world/energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/double_pair.hpp"
#include "engine/core/same_bits.hpp"

namespace benthic {

namespace {

// Consecutive cells absorb against one list of candidate sources.
constexpr std::size_t kAbsorbGroup = 32;
// Sources that reach no farther than this many R_t0 are found through the source index's
// buckets; the others (drained far below their initial content) are visited for every group.
constexpr double kNearReach = 1.5;
// The margin around a single group's box within which the sources that may reach it are kept (a
// speed knob only).
constexpr double kKeptMargin = 16.0;

// The squared distance from a box beyond which a source offers nothing, with a wide margin (1e-3
// relative, against the 1e-9 of the per-cell cutoff), so that every cell in a box farther away
// fails that cutoff too: infinite (every box is within reach) when there is no zero distance to
// rely on. rk = C_t / C_t0 as the per-cell cutoff computes it.
double box_reach_limit(double rk, double reach2, bool reach_exponent_one) {
  if (!(rk > 0)) return std::numeric_limits<double>::infinity();
  // The squared zero distance: d^2 rk^2 = R^2 (exponent 1) or d^2 rk = R^2 (exponent 2).
  const double zero_d2 = reach_exponent_one ? reach2 / (rk * rk) : reach2 / rk;
  return zero_d2 * 1.001 + 1.0;
}

// Whether a source at `at` may offer nutrient anywhere in the box [lo, hi] (`limit` from
// box_reach_limit). Rounding is monotonic, so no cell's squared distance to the source is below
// the box's.
bool may_reach(const Vec3& at, const Vec3& lo, const Vec3& hi, double limit) {
  return !(box_distance_sq(lo, hi, at.x(), at.y(), at.z()) > limit);  // NaN: a candidate
}

}  // namespace

void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources) {
  AbsorptionScratch scratch;
  absorb_energy(params, cells, bio, sources, scratch);
}

void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources, AbsorptionScratch& scratch,
                   SourceChanges changes) {
  std::vector<std::uint32_t>& candidates = scratch.candidates;
  std::vector<double>& ratio = scratch.ratio;
  std::vector<double>& peak = scratch.peak;
  std::vector<double>& limit = scratch.limit;
  const double dt = params.simulation.dt;
  const auto& e = params.energy;
  const bool reach_exponent_one = params.nutrient.reach_exponent == 1;
  const double reach2 = params.nutrient.reach * params.nutrient.reach;
  const double sense_below = params.nutrient.sense_below;
  // 1 / R_t0^e, as available_nutrient computes it.
  const double reach_power = reach_exponent_one ? params.nutrient.reach : reach2;
  const double inverse = 1.0 / reach_power;
  // The largest offer of a source, C_t r, or +inf where that bound is not used.
  const auto peak_offer = [&](const NutrientSource& s, double rk) {
    return inverse > 0 && s.initial > 0 ? s.content * rk : std::numeric_limits<double>::infinity();
  };
  // Per source, kept current as cells drain it: the ratio, the peak and the box limit, derived
  // from the source as it was (kept beside them, so that only sources that changed since the
  // last call are derived again), and its reach in the source index.
  const auto refresh = [&](std::uint32_t k) {
    const NutrientSource& s = sources[k];
    ratio[k] = s.content / s.initial;
    peak[k] = peak_offer(s, ratio[k]);
    limit[k] = box_reach_limit(ratio[k], reach2, reach_exponent_one);
    scratch.derived_from[k] = s;
    scratch.index.set_reach(k, limit[k]);
    // A source outside the kept sources that may now reach their box makes them stale.
    if (scratch.kept_valid && !scratch.kept_mark[k] &&
        may_reach(s.position, scratch.kept_lo, scratch.kept_hi, limit[k]))
      scratch.kept_valid = false;
  };
  const bool same_world = same_bits(scratch.reach2, reach2) &&
                          same_bits(scratch.inverse, inverse) &&
                          scratch.reach_exponent_one == reach_exponent_one;
  ratio.resize(sources.size());
  peak.resize(sources.size());
  limit.resize(sources.size());
  scratch.reach2 = reach2;
  scratch.inverse = inverse;
  scratch.reach_exponent_one = reach_exponent_one;
  for (const std::uint32_t k : scratch.drained) scratch.drained_mark[k] = 0;
  scratch.drained.clear();
  const bool same_sources = scratch.derived_from.size() == sources.size();
  if (!same_world || !same_sources) {
    scratch.kept_valid = false;
    scratch.kept.clear();
    scratch.kept_mark.assign(sources.size(), 0);
    scratch.drained_mark.assign(sources.size(), 0);
  }
  // Sources that only the last call changed are as it derived them: nothing to compare.
  if (!(changes == SourceChanges::only_absorption && same_world && same_sources) &&
      derive_changed_sources(sources, scratch.derived_from, !same_world, refresh)) {
    scratch.index.build(sources, kNearReach * params.nutrient.reach, limit);
    scratch.kept_valid = false;
  }
  const std::size_t n = cells.size();
  for (std::size_t first = 0; first < n; first += kAbsorbGroup) {
    const std::size_t last = std::min(n, first + kAbsorbGroup);
    // The candidates of a group: sources that may reach the box of its cells in the mud, with
    // the contents as the earlier groups left them. Only candidates are drained within the
    // group, so every other source still offers nothing to any of its cells.
    // The lowest nutrient level among them, too: within a call peaks only fall and levels only
    // rise, so a source whose peak is at or below it is skipped by every cell of the group
    // (-inf when a level is NaN, which the per-cell test never skips on).
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
    bool any = false;
    double lowest_level = std::numeric_limits<double>::infinity();
    for (std::size_t i = first; i < last; ++i) {
      const Vec3& at = cells.position[i];
      if (at.y() > sense_below) continue;
      lo = any ? Vec3(lo.cwiseMin(at)) : at;
      hi = any ? Vec3(hi.cwiseMax(at)) : at;
      any = true;
      const double level = bio.nutrient[i];
      lowest_level = std::isnan(level) ? -std::numeric_limits<double>::infinity()
                                       : std::min(lowest_level, level);
    }
    candidates.clear();
    if (any) {
      const bool finite_box = lo.allFinite() && hi.allFinite();
      const auto consider = [&](std::uint32_t k) {
        const NutrientSource& s = sources[k];
        if (s.content <= 0 || peak[k] <= lowest_level) return;  // skipped by every cell below
        if (!finite_box || may_reach(s.position, lo, hi, limit[k])) candidates.push_back(k);
      };
      if (finite_box && n <= kAbsorbGroup) {
        // One group: its candidates come from the kept sources while its box lies inside
        // theirs. Every source that may reach the group's box may reach theirs (rounding is
        // monotonic), so it is among them, and the candidates are the same list.
        const bool inside = (scratch.kept_lo.array() <= lo.array()).all() &&
                            (hi.array() <= scratch.kept_hi.array()).all();
        if (!scratch.kept_valid || !inside) {
          for (const std::uint32_t k : scratch.kept) scratch.kept_mark[k] = 0;
          scratch.kept.clear();
          const Vec3 margin = Vec3::Constant(kKeptMargin);
          scratch.kept_lo = lo - margin, scratch.kept_hi = hi + margin;
          scratch.index.for_each_candidate(scratch.kept_lo, scratch.kept_hi, [&](std::uint32_t k) {
            if (may_reach(sources[k].position, scratch.kept_lo, scratch.kept_hi, limit[k]))
              scratch.kept.push_back(k), scratch.kept_mark[k] = 1;
          });
          scratch.kept_valid = true;
        }
        for (const std::uint32_t k : scratch.kept) consider(k);
      } else if (finite_box) {
        scratch.index.for_each_candidate(lo, hi, consider);
      } else {
        for (std::uint32_t k = 0; k < sources.size(); ++k) consider(k);
      }
    }
    for (std::size_t i = first; i < last; ++i) {
      const double area = cells.free_area[i];
      // dp = level - sensed < 0 when the sensed value exceeds the level: the cell gains Q > 0.
      if (bio.sensed_light[i] > bio.light[i]) {
        const double dp = std::max(0.0, bio.light[i]) - std::max(0.0, bio.sensed_light[i]);
        bio.light[i] += darcy_transfer(e, dt, area, dp, e.absorption_length);
      }
      const Vec3& at = cells.position[i];
      if (at.y() > sense_below) continue;  // nothing to absorb
      // The cell's level, held here while only this loop changes it; plain pointers, which the
      // writes below cannot make the compiler reload (the vectors are not resized in the loop).
      double level = bio.nutrient[i];
      const double* const peak_of = peak.data();
      const double* const ratio_of = ratio.data();
      NutrientSource* const source = sources.data();
      for (const std::uint32_t k : candidates) {
        // The offer never exceeds its peak C_t r (at d = 0; rounding is monotonic): a level at
        // or above the peak takes nothing, whatever the distance. Most candidates end here, so
        // this test comes first (the tests below only skip, so their order does not matter).
        if (peak_of[k] <= level) continue;
        NutrientSource& s = source[k];
        if (s.content <= 0) continue;
        // Out of reach: (d / R)^e r >= 1 means the source offers 0. Tested on squares, with a
        // margin so that the borderline cases still go through the exact formula (the result is
        // the same bits as without this shortcut).
        const double rk = ratio_of[k];  // s.content / s.initial
        const double d2 = (s.position - at).squaredNorm();
        const double scaled = reach_exponent_one ? d2 * rk * rk : d2 * rk;
        if (scaled >= reach2 * (1.0 + 1e-9)) continue;
        // available_nutrient(params.nutrient, s, at, 1.0), inline: `at` is below sense_below,
        // the content positive, and rk is its ratio.
        double offered = 0.0;
        if (s.content > 0 && s.initial > 0) {
          const double sd2 =
              nutrient_distance_sq(s.position.x(), s.position.y(), s.position.z(), at);
          if (reach_exponent_one)
            offered = nutrient_offer<1>(sd2, s.content, rk, inverse, 1.0);
          else if (params.nutrient.reach_exponent == 2)
            offered = nutrient_offer<2>(sd2, s.content, rk, inverse, 1.0);
          else
            offered = available_nutrient(params.nutrient, s, at, 1.0);  // throws
        }
        if (offered <= level) continue;
        const double dp = std::max(0.0, level) - std::max(0.0, offered);
        const double gained = darcy_transfer(e, dt, area, dp, e.absorption_length);
        s.content -= gained;
        refresh(k);
        if (!scratch.drained_mark[k]) scratch.drained_mark[k] = 1, scratch.drained.push_back(k);
        level += gained;
      }
      bio.nutrient[i] = level;
    }
  }
}

void exchange_energy(const WorldParams& params, const std::vector<Contact>& contacts,
                     CellBiology& bio) {
  // Nutrient (lane 0) and light (lane 1) per contact in one pass: each level only ever reads and
  // writes its own array, so every value sees the same operations in the same order as two
  // passes would do.
  const double dt = params.simulation.dt;
  std::vector<double>& nutrient = bio.nutrient;
  std::vector<double>& light = bio.light;
  const DoublePair zero(0.0);
  for (const Contact& c : contacts) {
    if (c.alpha <= params.adhesion.real_threshold) continue;
    const DoublePair level_a(nutrient[c.a], light[c.a]), level_b(nutrient[c.b], light[c.b]);
    const DoublePair dp = max_of(zero, level_b) - max_of(zero, level_a);
    const DoublePair flow = darcy_transfer(params.energy, dt, c.adhesion_area, dp, c.distance);
    nutrient[c.a] -= lane(flow, 0);
    nutrient[c.b] += lane(flow, 0);
    light[c.a] -= lane(flow, 1);
    light[c.b] += lane(flow, 1);
  }
}

}  // namespace benthic
