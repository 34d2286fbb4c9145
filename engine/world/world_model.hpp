// The constant description of one evaluation's world (MuJoCo's mjModel): the parameters, the
// genome's network and the genome's hash. Every stage of a step reads it; none writes it.
#pragma once

#include <cstdint>

#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"
#include "engine/grn/network.hpp"
#include "engine/world/cell_noise.hpp"

namespace benthic {

struct WorldModel {
  // Throws std::invalid_argument when the genome does not fit the GRN parameters.
  WorldModel(const WorldParams& world_params, const Genome& genome);

  WorldParams params;
  GrnNetwork network;
  std::uint64_t genome_hash;  // keys the cells' noise under world.noise_keying = "genome"

  // What every cell's noise is seeded from, besides the cell itself (SPEC 8).
  NoiseOrigin noise_origin() const {
    return {params.simulation.noise_keying, static_cast<std::uint64_t>(params.simulation.seed),
            genome_hash, params.simulation.noise_seed, params.simulation.noise_seed_scope};
  }
};

}  // namespace benthic
