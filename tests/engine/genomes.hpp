// Hand-made genomes whose GRN drives one output to 1 and every other output to 0 from the first
// step on: every input has id 0; the favoured output is fully enhanced by them (enh 0) and not
// inhibited (inh 32); every other output is the reverse. Under both affinity rules' regulator /
// target conventions the affinities are then 32 or 0.
#pragma once

#include <initializer_list>

#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"

namespace benthic::test {

inline Genome genome_favouring(std::initializer_list<Output> favoured, const GrnParams& grn) {
  Genome g;
  const int inputs = grn.bias_input ? kMaxInputs : kMaxInputs - 1;
  const bool target_tags_on_target = grn.affinity == AffinityRule::paper;
  // paper: a target's enh/inh against a regulator's id; original-2016: a regulator's enh/inh
  // against a target's id. Inputs are regulators, outputs targets.
  for (int i = 0; i < inputs; ++i)
    g.inputs.push_back(target_tags_on_target ? Protein{0, 16, 16} : Protein{16, 0, 32});
  for (int o = 0; o < kOutputs; ++o) {
    bool on = false;
    for (Output f : favoured) on |= static_cast<int>(f) == o;
    if (target_tags_on_target)
      g.outputs.push_back(on ? Protein{16, 0, 32} : Protein{16, 32, 0});
    else
      g.outputs.push_back(on ? Protein{0, 16, 16} : Protein{32, 16, 16});
  }
  g.beta = 1.0;
  g.delta = 1.0;
  return g;
}

}  // namespace benthic::test
