// The job file's [world] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include <cstdint>

#include "engine/core/param_info.hpp"
#include "engine/core/vec.hpp"

namespace benthic {

// Where each cell's random numbers come from (SPEC §8).
enum class NoiseKeying { birth_position, genome };
inline constexpr EnumNames<NoiseKeying, 2> enum_names(NoiseKeying) {
  return {{{"birth_position", NoiseKeying::birth_position}, {"genome", NoiseKeying::genome}}};
}

// Which cells' birth_position seeds world.noise_seed is added to (SPEC 8): every cell's (the
// seed's and each daughter's trunc(x y + z)), or the seed cell's alone, as the 2016 program was
// reseeded for tests/data/reference-2016/reseeded_outcomes.csv (its daughters kept their
// position seeds, and so the draws of the default run wherever they were born at its places).
enum class NoiseSeedScope { every_cell, seed_cell };
inline constexpr EnumNames<NoiseSeedScope, 2> enum_names(NoiseSeedScope) {
  return {{{"every_cell", NoiseSeedScope::every_cell}, {"seed_cell", NoiseSeedScope::seed_cell}}};
}

// [world]: time, stop conditions, the seed cell, the cells' noise (SPEC §1, §2.1, §8).
struct SimulationParams {
  double dt = 1.0 / 150.0;        // time step
  double duration = 500.0;        // the run stops when the clock exceeds it
  int max_cells = 1000;           // the run stops as soon as there are more cells
  std::int64_t seed = 1000;       // world.seed: nutrient layout and every evaluation's streams
  Vec3 seed_position{0, -80, 0};  // where the seed cell starts
  double seed_light = 0.5;        // the seed's initial light level
  double seed_nutrient = 0.15;    // the seed's initial nutrient level
  double base_radius = 40.0;      // R_b: a cell's base radius
  // The 2016 rule in both presets: a cell's std::mt19937 is seeded from its birth centre, so
  // every genome meets the same draws while its cells are born at the same places (common
  // random numbers; the paper's figures were made so). `genome` gives each genome its own.
  NoiseKeying noise_keying = NoiseKeying::birth_position;
  std::int64_t noise_seed = 0;  // added to every cell's noise seed; 0 is the 2016 draw
  NoiseSeedScope noise_seed_scope = NoiseSeedScope::every_cell;  // birth_position only
  // Evolution's evaluations take the median survival over this many draws, noise seeds
  // noise_seed .. noise_seed + draws - 1 (a robustness study; 1 = one draw, as in the paper).
  int noise_draws = 1;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"dt", "time step (SPEC 1)", "time", 1e-6, 1.0}, dt);
    v(ParamInfo{"duration", "the run stops when the clock exceeds it (SPEC 1)", "time", 0, 1e7},
      duration);
    v(ParamInfo{"max_cells", "the run stops as soon as there are more cells (SPEC 1)", "cells", 1,
                1e7},
      max_cells);
    v(ParamInfo{"seed",
                "world seed: nutrient layout and every evaluation's random streams (SPEC 2.2, 8)",
                "", 0, 9.2e18},
      seed);
    v(ParamInfo{"seed_position", "initial centre of the seed cell (SPEC 2.1)", "length", -1e6, 1e6,
                3},
      seed_position);
    v(ParamInfo{"seed_light", "initial light level of the seed (SPEC 2.1)", "energy", 0, 1e6},
      seed_light);
    v(ParamInfo{"seed_nutrient", "initial nutrient level of the seed (SPEC 2.1)", "energy", 0, 1e6},
      seed_nutrient);
    v(ParamInfo{"base_radius", "R_b, a cell's base radius (SPEC 3)", "length", 1, 1e4},
      base_radius);
    v(ParamInfo{"noise_keying",
                "cells' noise: birth_position (the 2016 rule: a std::mt19937 per cell seeded "
                "from its birth centre, shared by all genomes) or genome (independent noise per "
                "genome) (SPEC 8)"},
      noise_keying);
    v(ParamInfo{"noise_seed",
                "added to every cell's noise seed: 0 is the 2016 program's draw, 1, 2, ... "
                "other draws (SPEC 8)",
                "", 0, 4294967295.0},
      noise_seed);
    v(ParamInfo{"noise_seed_scope",
                "birth_position keying: every_cell adds noise_seed to every cell's seed, "
                "seed_cell to the seed cell's alone (daughters keep trunc(x y + z), as the 2016 "
                "program was reseeded for reseeded_outcomes.csv) (SPEC 8)"},
      noise_seed_scope);
    v(ParamInfo{"noise_draws",
                "an evaluation in evolution is the median survival over this many noise draws "
                "(noise seeds noise_seed, noise_seed + 1, ...; descriptors of the median draw, "
                "the lower middle one for an even count); 1: one draw, as in the paper (SPEC 8)",
                "draws", 1, 1000},
      noise_draws);
  }
};

}  // namespace benthic
