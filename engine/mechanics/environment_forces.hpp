// Forces of the sea and the ground (SPEC.md §2.4): buoyancy and Stokes drag in the water,
// angular damping everywhere, and the mud's yield threshold.
#pragma once

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"

namespace benthic {

// Buoyancy (y > 0) and drag (y >= 0), added to the force now or queued for the next step when
// `environment.delay_external_forces` (2016).
void apply_water_forces(CellStore& cells, const WorldParams& params);

// The ground's threshold rule on the force of every cell in the ground (y < 0): a force of
// magnitude <= F_th = ground_threshold pi R_d^2 is cancelled, a larger one is reduced by F_th.
void apply_ground_threshold(CellStore& cells, const WorldParams& params);

// Torque -c omega on every cell.
void apply_angular_damping(CellStore& cells, const WorldParams& params);

}  // namespace benthic
