// Energy (SPEC.md §4): absorption of light and nutrient, Darcy exchange between adhering cells.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/world/cell_biology.hpp"
#include "engine/world/nutrient_sources.hpp"
#include "engine/world/source_index.hpp"

namespace benthic {

// Darcy's law as SPEC §4 writes it, Q = -dt k A dp / max(1, mu max(1, L)): the amount the
// receiver gains in one step, for dp = receiver's level - giver's level (each clipped at 0).
// For a lane type T (double, or DoublePair: nutrient and light through one contact at once).
template <class T>
T darcy_transfer(const EnergyParams& params, double dt, double area, T dp, double length) {
  return T(-dt * params.permeability * area) * dp /
         T(std::max(1.0, params.viscosity * std::max(1.0, length)));
}

// Reusable scratch of absorb_energy: the sources that may reach a group of cells and, per
// source, kept current as cells drain it, its content ratio C_t / C_t0, its largest offer C_t r
// and the squared distance from a group's box beyond which it offers nothing.
struct AbsorptionScratch {
  std::vector<std::uint32_t> candidates;
  std::vector<double> ratio, peak, limit;
  // What they were derived from: the sources as they were, and the reach.
  std::vector<NutrientSource> derived_from;
  double reach2 = 0, inverse = 0;
  bool reach_exponent_one = false;
  SourceIndex index;  // the sources that may reach a group's box
  // The sources the last call drained, each once, in the order of their first draining.
  std::vector<std::uint32_t> drained;
  std::vector<std::uint8_t> drained_mark;  // per source: in `drained`
  // When all cells form one group: the sources that may reach the box [kept_lo, kept_hi] around
  // it (valid while kept_valid), with kept_mark per source, from which its candidates are taken
  // while its box stays inside.
  bool kept_valid = false;
  Vec3 kept_lo = Vec3::Zero(), kept_hi = Vec3::Zero();
  std::vector<std::uint32_t> kept;
  std::vector<std::uint8_t> kept_mark;
};

// What changed the sources since the last call with a scratch.
enum class SourceChanges {
  unknown,          // anything: every source is compared with what the scratch derived it from
  only_absorption,  // nothing but that call (whose drains the scratch followed): none compared
};

// Cell by cell in creation order: light while sensed > level, then nutrient from each source in
// order whose available nutrient at the cell's centre exceeds its level (drained at once).
void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources, AbsorptionScratch& scratch,
                   SourceChanges changes = SourceChanges::unknown);
// The same with its own scratch.
void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources);

// Over contacts with alpha above the real-adhesion threshold, in contact order: first nutrient,
// then light, levels updated at once. What one cell gives, the other receives: the sum of the two
// levels is conserved (to the rounding of the two additions).
void exchange_energy(const WorldParams& params, const std::vector<Contact>& contacts,
                     CellBiology& bio);

}  // namespace benthic
