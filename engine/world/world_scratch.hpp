// What a step keeps from one step to the next only to go faster: the contact search's grid and
// Verlet list, the nutrient field's snapshot of the sources, absorption's candidate sources,
// buffers. Results never depend on it: a step with a fresh scratch leaves the state it would
// have left anyway, to the bit (tests/engine/world_scratch_test.cpp throws it away every K steps).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/mechanics/physics.hpp"
#include "engine/world/energy.hpp"
#include "engine/world/light.hpp"
#include "engine/world/morphogens.hpp"
#include "engine/world/nutrient_sources.hpp"
#include "engine/world/world_model.hpp"

namespace benthic {

struct WorldScratch {
  explicit WorldScratch(const WorldModel& model)
      : nutrient_field(model.params.nutrient), morphogens(model.params.morphogen) {}

  Physics physics;
  NutrientField nutrient_field;
  std::vector<std::uint32_t> unseen_drains;  // sources drained since the field's last update
  MorphogenField morphogens;
  LightScratch light;
  AbsorptionCandidates absorption;
  std::vector<std::size_t> due;    // cells whose morphogen refresh is due
  std::vector<std::uint8_t> keep;  // per cell: alive after the behaviour phase
};

}  // namespace benthic
