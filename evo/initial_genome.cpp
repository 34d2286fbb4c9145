#include "evo/initial_genome.hpp"

#include <stdexcept>
#include <string>

#include "engine/grn/random_genome.hpp"

namespace benthic {
namespace {

// The GRN parameters the evolution draws tags for: the engine's, at the evolution's precision.
GrnParams tag_params(int input_count) {
  GrnParams grn;
  grn.precision = kTagPrecision;
  grn.bias_input = input_count == kMaxInputs;
  return grn;
}

}  // namespace

Protein random_protein(RandomStream& rng) {
  return random_protein(tag_params(kMaxInputs), rng);
}

double random_coefficient(const EvolutionParams& params, RandomStream& rng) {
  return rng.uniform(params.coefficient_min, params.coefficient_max);
}

Genome initial_genome(int input_count, const EvolutionParams& params, RandomStream& rng) {
  if (input_count != kMaxInputs - 1 && input_count != kMaxInputs)
    throw std::invalid_argument("a genome has " + std::to_string(kMaxInputs - 1) + " or " +
                                std::to_string(kMaxInputs) + " inputs, not " +
                                std::to_string(input_count));
  return random_genome(tag_params(input_count),
                       {params.initial_regulatory, params.coefficient_min, params.coefficient_max},
                       rng);
}

}  // namespace benthic
