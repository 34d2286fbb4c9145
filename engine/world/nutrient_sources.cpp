#include "engine/world/nutrient_sources.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace benthic {
namespace {

// u = (lo + hi 2^32) / 2^64 - 0.5 from two consecutive outputs, lo first (SPEC §2.2). The sum is
// rounded to double like libstdc++'s generate_canonical, and kept below 1 as it does, so that
// u lies in [-0.5, 0.5).
double centred_uniform(std::mt19937& generator) {
  const double lo = static_cast<double>(generator());
  const double hi = static_cast<double>(generator());
  double canonical = (lo + hi * 0x1.0p32) * 0x1.0p-64;
  if (canonical >= 1.0) canonical = std::nextafter(1.0, 0.0);
  return canonical - 0.5;
}

double reach_power(double reach, int exponent) {
  if (exponent == 1) return reach;
  if (exponent == 2) return reach * reach;
  throw std::invalid_argument("nutrient.reach_exponent must be 1 or 2, not " +
                              std::to_string(exponent));
}

// Consecutive cells sensed against one list of candidate sources.
constexpr std::size_t kSenseGroup = 32;
// The side of the cells of space that order the sensing cells into groups (a speed knob only).
constexpr double kSenseCell = 64.0;
constexpr double kReachMargin = 1.001;
// Sources that reach no farther than this many R_t0 are found through the source index's
// buckets, the others (drained far below their initial content) are visited for every group.
constexpr double kNearReach = 1.5;
// The margin around a single sensing group's box within which its candidates are kept (a speed
// knob only: a cell that moves out of it has its group's candidates collected again).
constexpr double kKeptMargin = 16.0;

// Differences of f at point +- step along x, y, z, normalised; zero when all are 0.
template <class Field>
Vec3 normalised_central_difference(const Vec3& point, double step, const Field& f) {
  Vec3 g;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 ahead = point, behind = point;
    ahead[axis] += step;
    behind[axis] -= step;
    g[axis] = f(ahead) - f(behind);
  }
  const double norm = g.norm();
  return norm > 0.0 ? Vec3(g / norm) : Vec3::Zero();
}

bool offers_nothing(const NutrientSource& s) {
  return !(s.content > 0.0 && s.initial > 0.0);
}

}  // namespace

std::vector<NutrientSource> generate_nutrient_sources(const NutrientParams& params,
                                                      std::int64_t seed,
                                                      const Vec3& seed_position) {
  std::vector<NutrientSource> sources;
  if (params.sources < 1) return sources;
  sources.reserve(static_cast<std::size_t>(params.sources));
  sources.push_back({seed_position, params.quantity, params.quantity});

  std::mt19937 generator(static_cast<std::uint32_t>(seed));
  const double width = 2.0 * params.field_half_width;
  const double centre_y = params.field_top - params.field_depth / 2.0;
  for (int i = 1; i < params.sources; ++i) {
    const double z = width * centred_uniform(generator);
    const double y = params.field_depth * centred_uniform(generator) + centre_y;
    const double x = width * centred_uniform(generator);
    const double depth = std::abs(y + params.depth_offset);
    const double content =
        params.quantity * (1.0 + params.depth_coefficient * std::pow(depth, params.depth_exponent));
    sources.push_back({Vec3{x, y, z}, content, content});
  }
  return sources;
}

std::vector<NutrientSource> generate_nutrient_sources(const WorldParams& params) {
  return generate_nutrient_sources(params.nutrient, params.simulation.seed,
                                   params.simulation.seed_position);
}

double available_nutrient(const NutrientParams& params, const NutrientSource& source,
                          const Vec3& point, double kappa) {
  if (point.y() > params.sense_below || offers_nothing(source)) return 0.0;
  const double inverse = 1.0 / reach_power(params.reach, params.reach_exponent);
  const double ratio = source.content / source.initial;
  const double d2 =
      nutrient_distance_sq(source.position.x(), source.position.y(), source.position.z(), point);
  return params.reach_exponent == 1 ? nutrient_offer<1>(d2, source.content, ratio, inverse, kappa)
                                    : nutrient_offer<2>(d2, source.content, ratio, inverse, kappa);
}

NutrientField::NutrientField(const NutrientParams& params)
    : inverse_reach_power_(1.0 / reach_power(params.reach, params.reach_exponent)),
      sense_below_(params.sense_below),
      gradient_kappa_(params.gradient_kappa),
      gradient_step_(params.gradient_step),
      reach_exponent_(params.reach_exponent),
      near_reach_(kNearReach * params.reach) {}

void NutrientField::derive(std::uint32_t i, const NutrientSource& s) {
  x_[i] = s.position.x(), y_[i] = s.position.y(), z_[i] = s.position.z();
  // A source with nothing to give gets content and ratio 0: it then offers max(0, 0) = 0
  // without a branch in the loop.
  const bool empty = offers_nothing(s);
  content_[i] = empty ? 0.0 : s.content;
  ratio_[i] = empty ? 0.0 : s.content / s.initial;
  // A_s = 0 once d^e / R_t0^e * r >= 1, i.e. d^2 >= (R_t0^e / r)^(2/e); the margin keeps
  // rounding near that distance on the safe side.
  const double zero_power = 1.0 / (inverse_reach_power_ * ratio_[i]);  // d^e at the zero
  const double zero_sq = reach_exponent_ == 1 ? zero_power * zero_power : zero_power;
  reach_sq_[i] = empty ? -1.0 : zero_sq * kReachMargin + 1.0;
  index_.set_reach(i, reach_sq_[i]);
  // A source outside the kept candidates that now reaches their box makes them stale (one
  // inside them stays a candidate whatever its reach: the sums test every candidate exactly).
  if (kept_valid_ && !kept_mark_[i] &&
      !(box_distance_sq(kept_lo_, kept_hi_, x_[i], y_[i], z_[i]) > reach_sq_[i]))
    kept_valid_ = false;
}

void NutrientField::update(std::span<const NutrientSource> sources) {
  const std::size_t n = sources.size();
  x_.resize(n), y_.resize(n), z_.resize(n), content_.resize(n), ratio_.resize(n);
  reach_sq_.resize(n);
  if (derived_from_.size() != n) kept_valid_ = false, kept_.clear(), kept_mark_.assign(n, 0);
  // Only the sources that changed since the last update are derived again (absorption drains a
  // few of them per step; their positions never change, but are compared all the same).
  const bool moved = derive_changed_sources(sources, derived_from_, false,
                                            [&](std::uint32_t i) { derive(i, sources[i]); });
  if (moved) index_.build(sources, near_reach_, reach_sq_), kept_valid_ = false;
}

void NutrientField::update(std::span<const NutrientSource> sources,
                           std::span<const std::uint32_t> changed) {
  if (derived_from_.size() != sources.size()) return update(sources);
  bool moved = false;
  for (const std::uint32_t i : changed) {
    if (same_source(derived_from_[i], sources[i])) continue;
    moved = moved || !same_place(derived_from_[i], sources[i]);
    derived_from_[i] = sources[i];
    derive(i, sources[i]);
  }
  if (moved) index_.build(sources, near_reach_, reach_sq_), kept_valid_ = false;
}

template <int kExponent>
double NutrientField::sum(const Vec3& point, double kappa) const {
  const std::size_t n = x_.size();
  const double* x = x_.data();
  const double* y = y_.data();
  const double* z = z_.data();
  const double* content = content_.data();
  const double* ratio = ratio_.data();
  const double inverse = inverse_reach_power_;
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    total += nutrient_offer<kExponent>(nutrient_distance_sq(x[i], y[i], z[i], point), content[i],
                                       ratio[i], inverse, kappa);
  return total;
}

template <int kExponent>
double NutrientField::sum_candidates(std::span<const std::uint32_t> candidates, const Vec3& point,
                                     double kappa) const {
  double total = 0.0;
  for (const std::uint32_t i : candidates) {
    const double d2 = nutrient_distance_sq(x_[i], y_[i], z_[i], point);
    // Beyond reach_sq the source offers exactly 0 (at kappa >= 1), and adding +0 to the sum
    // (never negative) changes nothing: skip the rest of the formula.
    if (d2 > reach_sq_[i]) continue;
    total += nutrient_offer<kExponent>(d2, content_[i], ratio_[i], inverse_reach_power_, kappa);
  }
  return total;
}

template <int kExponent>
DoublePair NutrientField::sum_candidates(std::span<const std::uint32_t> candidates, const Vec3& a,
                                         const Vec3& b, double kappa) const {
  const DoublePair ax(a.x(), b.x()), ay(a.y(), b.y()), az(a.z(), b.z());
  const DoublePair zero(0.0);
  DoublePair total(0.0);
  for (const std::uint32_t i : candidates) {
    const DoublePair dx = DoublePair(x_[i]) - ax, dy = DoublePair(y_[i]) - ay,
                     dz = DoublePair(z_[i]) - az;
    const DoublePair d2 = dx * dx + dy * dy + dz * dz;  // nutrient_distance_sq, per lane
    const DoublePair offer =
        nutrient_offer<kExponent, DoublePair>(d2, DoublePair(content_[i]), DoublePair(ratio_[i]),
                                              DoublePair(inverse_reach_power_), DoublePair(kappa));
    // Where the one-point sum skips the source, this lane adds +0, which leaves a sum of
    // non-negative terms (never -0) unchanged: the lanes are the one-point sums to the bit.
    total = total + select(d2 > DoublePair(reach_sq_[i]), zero, offer);
  }
  return total;
}

void NutrientField::collect_candidates(const Vec3& lo, const Vec3& hi,
                                       std::vector<std::uint32_t>& out) {
  out.clear();
  index_.for_each_candidate(lo, hi, [&](std::uint32_t i) {
    if (box_distance_sq(lo, hi, x_[i], y_[i], z_[i]) <= reach_sq_[i]) out.push_back(i);
  });
}

void NutrientField::collect_candidates(std::span<const Vec3> group) {
  Vec3 lo = group[0], hi = group[0];
  for (const Vec3& p : group) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  collect_candidates(lo, hi, candidates_);
}

double NutrientField::available(const Vec3& point, double kappa) const {
  if (point.y() > sense_below_) return 0.0;
  return reach_exponent_ == 1 ? sum<1>(point, kappa) : sum<2>(point, kappa);
}

void NutrientField::sense_group(std::span<const Vec3> positions,
                                std::span<const std::uint32_t> cells,
                                std::span<const std::uint32_t> candidates,
                                std::span<double> sensed) const {
  // Two cells at a time, the last odd one alone.
  std::size_t g = 0;
  for (; g + 2 <= cells.size(); g += 2) {
    const std::uint32_t i = cells[g], j = cells[g + 1];
    const DoublePair both_sums =
        reach_exponent_ == 1 ? sum_candidates<1>(candidates, positions[i], positions[j], 1.0)
                             : sum_candidates<2>(candidates, positions[i], positions[j], 1.0);
    sensed[i] = lane(both_sums, 0);
    sensed[j] = lane(both_sums, 1);
  }
  if (g < cells.size()) {
    const std::uint32_t i = cells[g];
    sensed[i] = reach_exponent_ == 1 ? sum_candidates<1>(candidates, positions[i], 1.0)
                                     : sum_candidates<2>(candidates, positions[i], 1.0);
  }
}

void NutrientField::sense(std::span<const Vec3> positions, std::span<double> sensed) {
  // Candidates keep source order, and every source left out adds exactly +0 to a sum of
  // non-negative terms: the result is the full sum's to the bit, whichever cells share a group.
  // Groups are made of nearby cells (below sense_below, sorted by a coarse cell of space), so
  // that each group's box, and with it its candidate list, stays small.
  // Few cells make one group in creation order (the order of a group's cells does not matter).
  group_cells_.clear();
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  bool single = true;
  for (std::size_t i = 0; i < positions.size() && single; ++i) {
    const Vec3& p = positions[i];
    if (p.y() > sense_below_) continue;
    lo = group_cells_.empty() ? p : Vec3(lo.cwiseMin(p));
    hi = group_cells_.empty() ? p : Vec3(hi.cwiseMax(p));
    group_cells_.push_back(static_cast<std::uint32_t>(i));
    single = group_cells_.size() <= kSenseGroup;
  }
  if (single && lo.allFinite() && hi.allFinite()) {
    for (std::size_t i = 0; i < positions.size(); ++i)
      if (positions[i].y() > sense_below_) sensed[i] = 0.0;
    if (group_cells_.empty()) return;
    // The kept candidates serve while the group's box lies inside theirs: every source that
    // reaches the group's box reaches theirs (rounding is monotonic), so it is among them.
    const bool inside =
        (kept_lo_.array() <= lo.array()).all() && (hi.array() <= kept_hi_.array()).all();
    if (!kept_valid_ || !inside) {
      for (const std::uint32_t k : kept_) kept_mark_[k] = 0;
      const Vec3 margin = Vec3::Constant(kKeptMargin);
      kept_lo_ = lo - margin, kept_hi_ = hi + margin;
      collect_candidates(kept_lo_, kept_hi_, kept_);
      for (const std::uint32_t k : kept_) kept_mark_[k] = 1;
      kept_valid_ = true;
    }
    sense_group(positions, group_cells_, kept_, sensed);
    return;
  }
  order_.clear();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    if (p.y() > sense_below_) {
      sensed[i] = 0.0;
      continue;
    }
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
  for (std::size_t first = 0; first < order_.size(); first += kSenseGroup) {
    const std::size_t count = std::min(kSenseGroup, order_.size() - first);
    group_.clear();
    group_cells_.clear();
    for (std::size_t g = first; g < first + count; ++g) {
      group_.push_back(positions[order_[g].second]);
      group_cells_.push_back(order_[g].second);
    }
    collect_candidates(group_);
    sense_group(positions, group_cells_, candidates_, sensed);
  }
}

Vec3 NutrientField::gradient(const Vec3& point) {
  // The sum at each sample point over the sources that can reach the box of the six samples:
  // the others offer exactly 0 there, as in sense(). reach_sq_ is the zero distance at kappa = 1;
  // a larger kappa only brings the zero nearer, so for kappa >= 1 it still bounds every source
  // that offers anything. Otherwise (and for a non-finite point) every source is summed.
  if (!(gradient_kappa_ >= 1.0) || !point.allFinite())
    return normalised_central_difference(
        point, gradient_step_, [&](const Vec3& p) { return available(p, gradient_kappa_); });
  // The samples' box: each corner coordinate is a sample's (point[k] -+ step, rounded alike).
  const Vec3 step = Vec3::Constant(gradient_step_);
  collect_candidates(std::array<Vec3, 2>{point - step, point + step});
  return normalised_central_difference(point, gradient_step_, [&](const Vec3& p) {
    if (p.y() > sense_below_) return 0.0;
    return reach_exponent_ == 1 ? sum_candidates<1>(candidates_, p, gradient_kappa_)
                                : sum_candidates<2>(candidates_, p, gradient_kappa_);
  });
}

Vec3 nutrient_gradient(const NutrientParams& params, std::span<const NutrientSource> sources,
                       const Vec3& point) {
  return normalised_central_difference(point, params.gradient_step, [&](const Vec3& p) {
    double total = 0.0;
    for (const NutrientSource& s : sources)
      total += available_nutrient(params, s, p, params.gradient_kappa);
    return total;
  });
}

}  // namespace benthic
