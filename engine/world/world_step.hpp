// One time step of the cell world (SPEC.md §5.1), as stages over the constant model, the state
// they change and a scratch they may reuse (as mj_step(const mjModel*, mjData*) does).
#pragma once

#include "engine/world/world_model.hpp"
#include "engine/world/world_scratch.hpp"
#include "engine/world/world_state.hpp"

namespace benthic {

// The whole step, in SPEC order: 1 the clock, 2 sensing, 3 energy, 4 morphogen emitters, 5 GRN
// inputs and division axes, 6 physics, 7 behaviour (engine/world/behaviour.hpp), 8 daughters (at
// the end of the arrays already). Throws NumericalError when the state stops being finite.
void step(const WorldModel& model, WorldState& state, WorldScratch& scratch);

// 2. The nutrient field at every cell (c_n) and the light that reaches it (c_l).
void sense(const WorldModel& model, WorldState& state, WorldScratch& scratch);
// 3. Absorption of light and nutrient (which drains the sources), then Darcy exchange between
// adhering cells.
void transfer_energy(const WorldModel& model, WorldState& state, WorldScratch& scratch);
// 4. The morphogen emitters from the emissions of the last behaviour phase.
void place_morphogen_emitters(const WorldState& state, WorldScratch& scratch);
// 5. Morphogens sensed where their refresh is due, every cell's GRN inputs, and the division
// axis of each cell whose growth started in the last step.
void write_grn_inputs(const WorldModel& model, WorldState& state, WorldScratch& scratch);

}  // namespace benthic
