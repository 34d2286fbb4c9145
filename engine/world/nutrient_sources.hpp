// Nutrient sources in the ground (SPEC.md §2.2) and the nutrient gradient (SPEC §5.5).
//
// A source holds a content C_t that absorption drains; its initial content C_t0 sets the ratio
// r = C_t / C_t0 that scales both its strength and its reach term. The available nutrient of a
// source at a point P, with d = |P_s - P| and R_t0 the reach radius, is
//     A_s(P, kappa) = max(0, C_t (1 - (d / R_t0)^e r kappa) r),   0 when P.y > sense_below,
// and a source with C_t <= 0 offers nothing. Note that the reach term is multiplied by r: a
// depleted source is weaker everywhere near it (its peak C_t r falls as r^2) but its zero
// distance R_t0 / (r kappa)^(1/e) grows (SPEC's formula, the 2016 code's behaviour).
#pragma once

#include <algorithm>

#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "engine/core/double_pair.hpp"
#include "engine/core/positive_part.hpp"
#include "engine/core/vec.hpp"
#include "engine/core/world_params.hpp"
#include "engine/world/nutrient_source.hpp"
#include "engine/world/sensing_candidates.hpp"

namespace benthic {

// The world generator of SPEC §2.2: source 0 at the seed with content Q_n, then N_s - 1 sources
// drawn from std::mt19937(seed mod 2^32), each from three uniforms in the order z, y, x.
std::vector<NutrientSource> generate_nutrient_sources(const NutrientParams& params,
                                                      std::int64_t seed, const Vec3& seed_position);
// The same for a world's parameters (world.seed, world.seed_position).
std::vector<NutrientSource> generate_nutrient_sources(const WorldParams& params);

// A_s from the squared distance: the single formula behind every nutrient value, so that the
// per-source and the summed paths agree to the bit (inline: absorption calls it per cell and
// source).
// Written for a lane type T (double, or DoublePair: two cells' values at once, see
// engine/core/double_pair.hpp); max_of(0, offer) is offer > 0 ? offer : 0 in every lane (maxsd).
template <int kExponent, class T = double>
inline T nutrient_offer(T distance_sq, T content, T ratio, T inverse_reach_power, T kappa) {
  const T distance_power = kExponent == 1 ? sqrt_of(distance_sq) : distance_sq;
  const T reach_term = distance_power * inverse_reach_power * ratio * kappa;
  const T offer = content * (T(1.0) - reach_term) * ratio;
  return max_of(T(0.0), offer);
}

// The squared distance every nutrient value uses, from a source at (ax, ay, az) to b.
inline double nutrient_distance_sq(double ax, double ay, double az, const Vec3& b) {
  const double dx = ax - b.x(), dy = ay - b.y(), dz = az - b.z();
  return dx * dx + dy * dy + dz * dz;
}

// A_s(point, kappa) of one source: what absorption reads, source by source (SPEC §4).
double available_nutrient(const NutrientParams& params, const NutrientSource& source,
                          const Vec3& point, double kappa);

// The nutrient gradient at `point` from the sources as they are now (see NutrientField::gradient);
// equal to the bit to NutrientField::gradient after update(sources).
Vec3 nutrient_gradient(const NutrientParams& params, std::span<const NutrientSource> sources,
                       const Vec3& point);

// A snapshot of every source, laid out for fast sums over all of them. Refresh it with `update`
// whenever contents changed (absorption) and before sensing; its sums give the same bits as
// summing `available_nutrient` over the sources in order.
class NutrientField {
 public:
  explicit NutrientField(const NutrientParams& params);

  // Copies positions and contents; allocates only when the number of sources grows.
  void update(std::span<const NutrientSource> sources);
  // The same when the sources differ from those of the last update only at the indices in
  // `changed` (in any order, repeats allowed): only those are compared and derived again. The
  // first update, or one with another number of sources, derives every source.
  void update(std::span<const NutrientSource> sources, std::span<const std::uint32_t> changed);

  // Sum over sources of A_s(point, kappa), in source order.
  double available(const Vec3& point, double kappa) const;
  // The sensed nutrient c_n of a cell centred at `point` (kappa = 1).
  double sensed(const Vec3& point) const { return available(point, 1.0); }
  // c_n of every cell: sensed[i] = sensed(positions[i]), to the bit. Each group of nearby cells
  // sums only the sources that SensingCandidates lists for it: the others would add exactly +0.
  void sense(std::span<const Vec3> positions, std::span<double> sensed);
  // The normalised central-difference gradient of `available(., gradient_kappa)` sampled at
  // point +- gradient_step along x, y, z; the zero vector when every difference is 0. The
  // division axis is dn_axis_sign times this (the caller applies the sign). It reads the
  // snapshot: after absorption has drained sources, update() first (or use nutrient_gradient).
  Vec3 gradient(const Vec3& point);

  // The sources' index (see SensingCandidates::source_index).
  const SourceIndex& source_index() const { return candidates_.source_index(); }

 private:
  template <int kExponent>
  double sum(const Vec3& point, double kappa) const;
  template <int kExponent>
  double sum_candidates(std::span<const std::uint32_t> candidates, const Vec3& point,
                        double kappa) const;
  // The same for two points at once, one per lane.
  template <int kExponent>
  DoublePair sum_candidates(std::span<const std::uint32_t> candidates, const Vec3& a, const Vec3& b,
                            double kappa) const;
  // Sums the cells `cells` (indices into positions) against `candidates`, two at a time.
  void sense_group(std::span<const Vec3> positions, std::span<const std::uint32_t> cells,
                   std::span<const std::uint32_t> candidates, std::span<double> sensed) const;
  // Derives the snapshot of source i from s.
  void derive(std::uint32_t i, const NutrientSource& s);
  SensingCandidates::Reach reach() const { return {x_, y_, z_, reach_sq_}; }

  double inverse_reach_power_;  // 1 / R_t0^e
  double sense_below_;
  double gradient_kappa_;
  double gradient_step_;
  int reach_exponent_;
  // Per source: position, content C_t and ratio r (both 0 for a source with nothing to give).
  std::vector<double> x_, y_, z_, content_, ratio_;
  // Per source, the squared distance beyond which it offers exactly 0 at kappa = 1 (with a
  // safety margin); negative for a source with nothing to give.
  std::vector<double> reach_sq_;
  std::vector<NutrientSource> derived_from_;  // the sources as update() last derived them
  SensingCandidates candidates_;              // which sources each group of cells sums
};

}  // namespace benthic
