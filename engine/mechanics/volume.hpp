// Volume conservation through the dynamic radius (SPEC.md §3.1).
#pragma once

#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"

namespace benthic {

// V (and, when `with_area`, A) of every cell from the stored contact planes and the current R_d.
void compute_volumes(CellStore& cells, const std::vector<Contact>& contacts,
                     const WorldParams& params, bool with_area);

// The free membrane area of every cell: A minus its contact disks, at least 0.
void compute_free_areas(CellStore& cells, const std::vector<Contact>& contacts);

// p = F_v / A, then the dynamic radius update and clamp of every cell.
void update_pressures_and_radii(CellStore& cells, const WorldParams& params);

}  // namespace benthic
