// Volume conservation through the dynamic radius (SPEC.md §3.1).
#pragma once

#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"

namespace benthic {

// A of every cell from the stored contact planes (those of the previous contact update) and the
// current R_d, at least min_area_fraction of the rest area (phase 6a). V with the new planes
// comes later, from apply_contact_forces_and_measure; nothing reads V in between, so 6a does
// not compute it.
void compute_areas(CellStore& cells, const std::vector<Contact>& contacts,
                   const WorldParams& params);

// p = F_v / A, then the dynamic radius update and clamp of every cell.
void update_pressures_and_radii(CellStore& cells, const WorldParams& params);

}  // namespace benthic
