// WorldParams: the constant description of the cell world (SPEC.md §1-§6), one struct per
// job-file section, each in engine/core/params/ with its fields' units, job-file keys and ranges.
// Member defaults are the `paper` preset; `world_params(Preset)` applies the `original-2016`
// overrides.
//
// Every quirk of the 2016 code is a parameter too (an enum or a number), so that the engine has
// no `if (preset == ...)` anywhere: the preset only chooses values.
#pragma once

#include <string>
#include <vector>

#include "engine/core/params/adhesion_params.hpp"
#include "engine/core/params/descriptor_params.hpp"
#include "engine/core/params/energy_params.hpp"
#include "engine/core/params/environment_params.hpp"
#include "engine/core/params/grn_params.hpp"
#include "engine/core/params/growth_params.hpp"
#include "engine/core/params/light_params.hpp"
#include "engine/core/params/mechanics_params.hpp"
#include "engine/core/params/morphogen_params.hpp"
#include "engine/core/params/nutrient_params.hpp"
#include "engine/core/params/simulation_params.hpp"
#include "engine/core/preset.hpp"

namespace benthic {

struct WorldParams {
  SimulationParams simulation;
  NutrientParams nutrient;
  LightParams light;
  EnvironmentParams environment;
  MechanicsParams mechanics;
  AdhesionParams adhesion;
  EnergyParams energy;
  GrowthParams growth;
  MorphogenParams morphogen;
  GrnParams grn;
  DescriptorParams descriptors;

  template <class V>
  void visit(V& v) {
    v.section("world", simulation);
    v.section("nutrient", nutrient);
    v.section("light", light);
    v.section("environment", environment);
    v.section("mechanics", mechanics);
    v.section("adhesion", adhesion);
    v.section("energy", energy);
    v.section("growth", growth);
    v.section("morphogen", morphogen);
    v.section("grn", grn);
    v.section("descriptors", descriptors);
  }

  // Consistency checks the per-field ranges cannot express; one message per problem.
  std::vector<std::string> validate() const;

  int input_count() const { return grn.bias_input ? 10 : 9; }
  int max_steps() const;  // the step budget implied by duration and dt
  bool duration_steps_overflow() const;
};

// The preset's world: member defaults with the preset's overrides applied.
WorldParams world_params(Preset preset);

}  // namespace benthic
