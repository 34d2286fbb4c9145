// Energy (SPEC.md §4): absorption of light and nutrient, Darcy exchange between adhering cells.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/world/absorption_candidates.hpp"
#include "engine/world/cell_biology.hpp"
#include "engine/world/nutrient_source.hpp"

namespace benthic {

// Darcy's law as SPEC §4 writes it, Q = -dt k A dp / max(1, mu max(1, L)): the amount the
// receiver gains in one step, for dp = receiver's level - giver's level (each clipped at 0).
// For a lane type T (double, or DoublePair: nutrient and light through one contact at once).
template <class T>
T darcy_transfer(const EnergyParams& params, double dt, double area, T dp, double length) {
  return T(-dt * params.permeability * area) * dp /
         T(std::max(1.0, params.viscosity * std::max(1.0, length)));
}

// SPEC §4, cell by cell in creation order: light while the sensed light exceeds the level, then
// nutrient from each source in order whose available nutrient at the cell's centre exceeds the
// level (drained at once). `candidates` says which sources are worth testing; `changes` what
// changed the sources since its last call; `same_places` an index of the same sources whose
// buckets the candidates may copy (the nutrient field's), or null.
void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources, AbsorptionCandidates& candidates,
                   SourceChanges changes = SourceChanges::unknown,
                   const SourceIndex* same_places = nullptr);
// The same with candidates of its own.
void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources);

// Over contacts with alpha above the real-adhesion threshold, in contact order: first nutrient,
// then light, levels updated at once. What one cell gives, the other receives: the sum of the two
// levels is conserved (to the rounding of the two additions).
void exchange_energy(const WorldParams& params, const std::vector<Contact>& contacts,
                     CellBiology& bio);

}  // namespace benthic
