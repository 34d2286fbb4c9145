#include "engine/world/world_state.hpp"

#include "engine/world/nutrient_sources.hpp"

namespace benthic {

WorldState initial_state(const WorldModel& model) {
  const SimulationParams& sim = model.params.simulation;
  WorldState s;
  s.sources = generate_nutrient_sources(model.params);
  const CellId seed{s.next_id++};
  s.cells.add(seed, sim.seed_position, 1.0, model.params);
  s.biology.add(kNoCell, sim.seed_light, sim.seed_nutrient,
                CellNoise::seed_cell(model.noise_origin(), seed));
  s.grn = model.network.initial_concentrations(16);
  return s;
}

Frame frame_of(const WorldState& state) {
  Frame f;
  f.step = state.steps;
  f.clock = state.clock;
  f.id = state.cells.id;
  f.parent = state.biology.parent;
  f.position = state.cells.position;
  f.radius = state.cells.radius;
  f.light = state.biology.light;
  f.nutrient = state.biology.nutrient;
  f.state = state.biology.state;
  return f;
}

}  // namespace benthic
