// Random genomes: the generation-0 genomes of a run and the proteins added by mutation
// (SPEC.md §6, §7).
#pragma once

#include "engine/core/random.hpp"
#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"

namespace benthic {

// What varies between the presets' initial genomes (evolution.initial_regulatory,
// evolution.coefficient_min / coefficient_max).
struct RandomGenomeShape {
  int regulatory = 0;            // regulatory proteins (paper 0, original-2016 1)
  double coefficient_min = 0.5;  // beta and delta are drawn uniformly in [min, max)
  double coefficient_max = 2.0;
};

// A protein with each tag uniform in {0, ..., precision}, drawn id, enh, inh.
Protein random_protein(const GrnParams& params, RandomStream& random);

// The grn's input count (9, or 10 with the bias) and kOutputs proteins, then shape.regulatory,
// all drawn by random_protein in that order (inputs, outputs, regulatory), then beta, then delta.
// This draw order is part of the stored-results contract.
Genome random_genome(const GrnParams& params, const RandomGenomeShape& shape, RandomStream& random);

}  // namespace benthic
