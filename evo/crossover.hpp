// GRNEAT crossover by protein alignment (SPEC.md §7, "Crossover (protein alignment)").
#pragma once

#include <cstddef>
#include <vector>

#include "engine/core/random.hpp"
#include "engine/grn/genome.hpp"
#include "evo/evo_params.hpp"

namespace benthic {

// Distance between two proteins' tags, in [0, 1]:
//  - paper: (0.75 |d id| + 0.125 |d enh| + 0.125 |d inh|) / p;
//  - original-2016: the Euclidean distance over the three tags divided by sqrt(3) p.
double protein_distance(AlignmentRule rule, const Protein& a, const Protein& b);

// The indices 0 .. count-1 in the lexicographic order of the names "r0", "r1", ...: r0, r1, r10,
// r11, ..., r19, r2, r20, ... (how the 2016 code's name-keyed maps ordered regulatory proteins).
std::vector<std::size_t> regulatory_name_order(std::size_t count);

// A regulatory protein of parent 1 aligned with one of parent 2 (indices into `regulatory`).
struct AlignedPair {
  std::size_t first = 0;
  std::size_t second = 0;
  friend bool operator==(const AlignedPair&, const AlignedPair&) = default;
};

// The pairs of regulatory proteins, in the order they were formed; every pair has
// distance < alignment_threshold and no protein is in two pairs.
//  - paper: parent 1's proteins in random order, each paired with the closest not-yet-paired
//    protein of parent 2 (the lowest index on equal distances).
//  - original-2016: the globally closest free pair first, at most max_aligned_pairs pairs; ties
//    go to the first pair in the 2016 scan, both parents' proteins in the lexicographic order of
//    their names r0, r1, r10, ..., r2 (SPEC 8; regulatory[k] is named "r" + k).
std::vector<AlignedPair> align_regulatory(const Genome& parent1, const Genome& parent2,
                                          const EvolutionParams& params, RandomStream& rng);

// A child of the two parents: beta, delta and each input and output protein from either parent
// with probability 1/2; one protein of each aligned pair, chosen with probability 1/2; each
// unpaired protein kept with probability unaligned_keep. The child's regulatory list is the pairs'
// proteins in alignment order, then parent 1's and parent 2's unpaired proteins in their order
// (original-2016: in the order of their names, as the 2016 code appended them); a
// protein is appended only while the list is below regulatory_cap (the cap holds in crossover for
// both cap scopes). The parents must have the same numbers of inputs and of outputs
// (std::invalid_argument otherwise).
Genome crossover(const Genome& parent1, const Genome& parent2, const EvolutionParams& params,
                 RandomStream& rng);

}  // namespace benthic
