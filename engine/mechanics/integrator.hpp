// The two integrators (SPEC.md §2.5): semi-implicit Euler in the sea (y >= 0) and, in the
// ground, motion without inertia (x += F dt^2 / m, no velocity carried between steps).
#pragma once

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"

namespace benthic {

void integrate(CellStore& cells, const WorldParams& params);

}  // namespace benthic
