// Random genome material: proteins, dynamics coefficients and the generation-0 genomes
// (SPEC.md §6, §7). Every draw comes from the stream passed in.
#pragma once

#include "engine/core/random.hpp"
#include "engine/grn/genome.hpp"
#include "evo/evo_params.hpp"

namespace benthic {

// Protein tags are integers in [0, kTagPrecision] (the precision p of SPEC §6; the evolution
// draws and mutates tags at this precision, the default of grn.precision).
inline constexpr int kTagPrecision = 32;

// A protein with its three tags drawn uniformly in [0, kTagPrecision].
Protein random_protein(RandomStream& rng);

// A dynamics coefficient (beta or delta) drawn uniformly in [coefficient_min, coefficient_max).
double random_coefficient(const EvolutionParams& params, RandomStream& rng);

// A generation-0 genome: `input_count` inputs (9 without the bias input, 10 with it), kOutputs
// outputs and `params.initial_regulatory` regulatory proteins, all random, then beta and delta.
// Throws std::invalid_argument for any other input count.
Genome initial_genome(int input_count, const EvolutionParams& params, RandomStream& rng);

}  // namespace benthic
