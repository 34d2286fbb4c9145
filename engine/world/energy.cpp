#include "engine/world/energy.hpp"

#include <algorithm>

#include "engine/core/double_pair.hpp"

namespace benthic {

void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources) {
  AbsorptionCandidates candidates;
  absorb_energy(params, cells, bio, sources, candidates);
}

void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources, AbsorptionCandidates& candidates,
                   SourceChanges changes, const SourceIndex* same_places) {
  const double dt = params.simulation.dt;
  const EnergyParams& e = params.energy;
  const double sense_below = params.nutrient.sense_below;
  const AbsorptionCandidates::Bounds bounds =
      candidates.prepare(params, sources, changes, same_places);
  // A plain pointer, which the drains below cannot make the compiler reload (the vector is not
  // resized here).
  NutrientSource* const source = sources.data();
  const std::size_t n = cells.size();
  for (std::size_t first = 0; first < n; first += AbsorptionCandidates::kGroup) {
    const std::size_t last = std::min(n, first + AbsorptionCandidates::kGroup);
    const std::span<const std::uint32_t> near =
        candidates.of_group(cells, bio, sources, first, last);
    for (std::size_t i = first; i < last; ++i) {
      const double area = cells.free_area[i];
      // Light: dp = level - sensed < 0 when the sensed value exceeds the level, the cell gains.
      if (bio.sensed_light[i] > bio.light[i]) {
        const double dp = std::max(0.0, bio.light[i]) - std::max(0.0, bio.sensed_light[i]);
        bio.light[i] += darcy_transfer(e, dt, area, dp, e.absorption_length);
      }
      const Vec3& at = cells.position[i];
      if (at.y() > sense_below) continue;  // no nutrient to absorb
      // Nutrient: the level is held here while only this loop changes it.
      double level = bio.nutrient[i];
      for (const std::uint32_t k : near) {
        NutrientSource& s = source[k];
        if (bounds.offers_at_most(k, s, level, at)) continue;  // only skips: to go faster
        const double offered = bounds.available(k, s, at, params.nutrient);
        if (offered <= level) continue;
        const double dp = std::max(0.0, level) - std::max(0.0, offered);
        const double gained = darcy_transfer(e, dt, area, dp, e.absorption_length);
        s.content -= gained;
        candidates.source_drained(k, s);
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
