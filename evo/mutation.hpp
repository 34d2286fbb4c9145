// GRNEAT mutation (SPEC.md §7): exactly one of delete, add or modify, drawn by their weights.
#pragma once

#include "engine/core/random.hpp"
#include "engine/grn/genome.hpp"
#include "evo/evo_params.hpp"

namespace benthic {

enum class MutationKind { delete_regulatory, add_regulatory, modify };

// Mutates `genome` in place and returns the kind drawn (with weights delete_weight, add_weight,
// modify_weight, normalised by their sum). A kind may leave the genome unchanged: delete with no
// regulatory protein, add at the cap when cap_scope = everywhere, a modify that redraws a value
// equal to the old one, or a per-protein modify that selects nothing.
//  - modify = one-parameter (paper): one of the 3N tags (inputs and outputs included) and beta,
//    delta, chosen uniformly, is redrawn uniformly.
//  - modify = per-protein (original-2016): each protein and each coefficient is mutated with
//    probability 3 / (N + 2); a protein mutation draws a tag index in {0, 1, 2, 3} and redraws
//    that tag, index 3 leaving the protein unchanged (the 2016 build's off-by-one).
MutationKind mutate(Genome& genome, const EvolutionParams& params, RandomStream& rng);

}  // namespace benthic
