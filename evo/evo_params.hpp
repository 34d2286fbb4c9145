// EvoParams: GRNEAT evolution and novelty search (SPEC.md §7). Member defaults are the `paper`
// preset; `evo_params(Preset)` applies the `original-2016` overrides.
#pragma once

#include <string>
#include <vector>

#include "engine/core/param_info.hpp"
#include "engine/core/preset.hpp"

namespace benthic {

enum class EliteRule { best, per_objective };
inline constexpr EnumNames<EliteRule, 2> enum_names(EliteRule) {
  return {{{"best", EliteRule::best}, {"per-objective", EliteRule::per_objective}}};
}

enum class CapScope { everywhere, crossover_only };
inline constexpr EnumNames<CapScope, 2> enum_names(CapScope) {
  return {{{"everywhere", CapScope::everywhere}, {"crossover-only", CapScope::crossover_only}}};
}

// Protein alignment of the crossover.
enum class AlignmentRule { paper, original_2016 };
inline constexpr EnumNames<AlignmentRule, 2> enum_names(AlignmentRule) {
  return {{{"paper", AlignmentRule::paper}, {"original-2016", AlignmentRule::original_2016}}};
}

// What a "modify" mutation changes.
enum class ModifyRule { one_parameter, per_protein };
inline constexpr EnumNames<ModifyRule, 2> enum_names(ModifyRule) {
  return {{{"one-parameter", ModifyRule::one_parameter}, {"per-protein", ModifyRule::per_protein}}};
}

// [evolution]
struct EvolutionParams {
  int population = 200;
  int generations = 300;  // evaluated populations: generations 0 .. generations - 1
  int tournament = 3;
  double crossover_rate = 0.3;
  double mutation_rate = 0.75;
  EliteRule elites = EliteRule::best;
  int regulatory_cap = 50;
  CapScope cap_scope = CapScope::everywhere;
  int initial_regulatory = 0;  // regulatory proteins of a generation-0 genome
  AlignmentRule alignment = AlignmentRule::paper;
  double alignment_threshold = 0.15;  // sigma_a
  double unaligned_keep = 1.0;        // probability of keeping an unpaired protein
  int max_aligned_pairs = 50;         // original-2016 alignment only
  double delete_weight = 0.15;
  double add_weight = 0.15;
  double modify_weight = 0.70;
  ModifyRule modify = ModifyRule::one_parameter;
  double coefficient_min = 0.5;  // beta and delta are drawn in [min, max]
  double coefficient_max = 2.0;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"population", "genomes per generation", "", 2, 1e6}, population);
    v(ParamInfo{"generations", "evaluated populations, generation 0 included", "", 1, 1e7},
      generations);
    v(ParamInfo{"tournament", "tournament size, drawn uniformly with replacement", "", 1, 1000},
      tournament);
    v(ParamInfo{"crossover_rate", "probability that a child is a crossover", "", 0, 1},
      crossover_rate);
    v(ParamInfo{"mutation_rate", "probability that a non-elite child is mutated", "", 0, 1},
      mutation_rate);
    v(ParamInfo{"elites", "best (paper: one elite, the best survival) or per-objective (2016)"},
      elites);
    v(ParamInfo{"regulatory_cap", "maximum number of regulatory proteins", "", 0, 10000},
      regulatory_cap);
    v(ParamInfo{"cap_scope", "where the cap applies: everywhere (paper) or crossover-only (2016)"},
      cap_scope);
    v(ParamInfo{"initial_regulatory", "regulatory proteins of a generation-0 genome", "", 0, 10000},
      initial_regulatory);
    v(ParamInfo{"alignment", "crossover alignment: paper (greedy, sigma_a) or original-2016"},
      alignment);
    v(ParamInfo{"alignment_threshold", "proteins align when their distance is below it", "", 0, 10},
      alignment_threshold);
    v(ParamInfo{"unaligned_keep", "probability of keeping an unpaired regulatory protein", "", 0,
                1},
      unaligned_keep);
    v(ParamInfo{"max_aligned_pairs", "at most this many pairs (original-2016 alignment)", "", 0,
                1e6},
      max_aligned_pairs);
    v(ParamInfo{"delete_weight", "weight of the delete-a-regulatory-protein mutation", "", 0, 1},
      delete_weight);
    v(ParamInfo{"add_weight", "weight of the add-a-regulatory-protein mutation", "", 0, 1},
      add_weight);
    v(ParamInfo{"modify_weight", "weight of the modify mutation", "", 0, 1}, modify_weight);
    v(ParamInfo{"modify", "one-parameter (paper) or per-protein (2016)"}, modify);
    v(ParamInfo{"coefficient_min", "beta and delta are drawn in [min, max]", "", 0, 100},
      coefficient_min);
    v(ParamInfo{"coefficient_max", "beta and delta are drawn in [min, max]", "", 0, 100},
      coefficient_max);
  }
};

// [novelty]
struct NoveltyParams {
  int k = 15;                   // nearest neighbours
  bool self_neighbour = false;  // 2016: an individual counts itself (distance 0)
  double nm0_threshold = 0.1;
  double nm1_threshold = 1.0;
  double nm2_threshold = 3.0;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"k", "novelty = mean distance to the k nearest neighbours", "", 1, 1e6}, k);
    v(ParamInfo{"self_neighbour", "an individual counts as its own neighbour (2016)"},
      self_neighbour);
    v(ParamInfo{"nm0_threshold", "archive insertion threshold for Nm0", "", 0, 1e9}, nm0_threshold);
    v(ParamInfo{"nm1_threshold", "archive insertion threshold for Nm1", "", 0, 1e9}, nm1_threshold);
    v(ParamInfo{"nm2_threshold", "archive insertion threshold for Nm2", "", 0, 1e9}, nm2_threshold);
  }
};

struct EvoParams {
  EvolutionParams evolution;
  NoveltyParams novelty;

  template <class V>
  void visit(V& v) {
    v.section("evolution", evolution);
    v.section("novelty", novelty);
  }
  std::vector<std::string> validate() const;
};

EvoParams evo_params(Preset preset);

}  // namespace benthic
