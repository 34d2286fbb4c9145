// One evaluation's world bundled: its model, its state and a scratch, for callers that step a
// world from its seed (simulate, tests, benchmarks). The step itself is
// step(model, state, scratch) (engine/world/world_step.hpp); this only holds the three.
#pragma once

#include "engine/world/world_model.hpp"
#include "engine/world/world_scratch.hpp"
#include "engine/world/world_state.hpp"
#include "engine/world/world_step.hpp"

namespace benthic {

struct World {
  // The seed cell and the nutrient sources (initial_state). Throws std::invalid_argument when
  // the genome does not fit the GRN parameters.
  World(const WorldParams& params, const Genome& genome)
      : model(params, genome), state(initial_state(model)), scratch(model) {}

  // One time step (SPEC 5.1). Throws NumericalError when the state stops being finite.
  void step() { benthic::step(model, state, scratch); }

  double clock() const { return state.clock; }
  int steps() const { return state.steps; }
  std::size_t cell_count() const { return state.cell_count(); }
  const CellStore& cells() const { return state.cells; }
  const CellBiology& biology() const { return state.biology; }
  const std::vector<Contact>& contacts() const { return state.contacts; }
  const std::vector<NutrientSource>& sources() const { return state.sources; }
  const GrnNetwork& network() const { return model.network; }
  const double* concentrations(std::size_t i) const { return state.concentrations(i); }
  Frame frame() const { return frame_of(state); }

  const WorldModel model;
  WorldState state;
  WorldScratch scratch;
};

}  // namespace benthic
