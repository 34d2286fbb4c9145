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

constexpr double kReachMargin = 1.001;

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
      candidates_(params.reach) {}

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
  candidates_.reach_changed(i, reach());
}

void NutrientField::update(std::span<const NutrientSource> sources) {
  const std::size_t n = sources.size();
  x_.resize(n), y_.resize(n), z_.resize(n), content_.resize(n), ratio_.resize(n);
  reach_sq_.resize(n);
  if (derived_from_.size() != n) candidates_.resize(n);
  // Only the sources that changed since the last update are derived again (absorption drains a
  // few of them per step; their positions never change, but are compared all the same).
  const bool moved = derive_changed_sources(sources, derived_from_, false,
                                            [&](std::uint32_t i) { derive(i, sources[i]); });
  if (moved) candidates_.sources_moved(sources, reach_sq_);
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
  if (moved) candidates_.sources_moved(sources, reach_sq_);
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
  // SPEC §5.5: c_n = the sum over sources, in source order, of A_s(P, 1); 0 above sense_below.
  // Candidates keep source order and leave out only sources that add exactly +0 to that sum of
  // non-negative terms: the result is the full sum's to the bit, whatever the groups.
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (positions[i].y() > sense_below_) sensed[i] = 0.0;
  candidates_.for_each_group(
      positions, sense_below_, reach(),
      [&](std::span<const std::uint32_t> cells, std::span<const std::uint32_t> near) {
        sense_group(positions, cells, near, sensed);
      });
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
  const Vec3 lo = (point - step).cwiseMin(point + step), hi = (point - step).cwiseMax(point + step);
  const std::span<const std::uint32_t> near = candidates_.near_box(lo, hi, reach());
  return normalised_central_difference(point, gradient_step_, [&](const Vec3& p) {
    if (p.y() > sense_below_) return 0.0;
    return reach_exponent_ == 1 ? sum_candidates<1>(near, p, gradient_kappa_)
                                : sum_candidates<2>(near, p, gradient_kappa_);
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
