// Step 7 of SPEC.md §5.1, the cells' behaviour: one GRN step for the organism, then cell by cell
// in creation order the life cycle of SPEC §5.2-§5.4, then the removal of the dead.
#pragma once

#include "engine/world/world_model.hpp"
#include "engine/world/world_scratch.hpp"
#include "engine/world/world_state.hpp"

namespace benthic {

// Per cell, in creation order: a cell out of light or nutrient dies; a living one ages, takes
// its emission and solidity from its GRN outputs, and lives its life cycle (a quiescent cell may
// start growing or die by apoptosis; a growing one grows, or divides at the division volume).
// Daughters are appended and behave from the next step on. Throws NumericalError when a living
// cell's GRN concentrations are not finite.
void behave(const WorldModel& model, WorldState& state, WorldScratch& scratch);

}  // namespace benthic
