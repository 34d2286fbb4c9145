#include "evo/evo_params.hpp"

#include <cmath>

namespace benthic {

EvoParams evo_params(Preset preset) {
  EvoParams p;  // member defaults are the `paper` preset
  if (preset == Preset::original_2016) {
    p.evolution.generations = 401;
    p.evolution.elites = EliteRule::per_objective;
    p.evolution.cap_scope = CapScope::crossover_only;
    p.evolution.initial_regulatory = 1;
    p.evolution.alignment = AlignmentRule::original_2016;
    p.evolution.alignment_threshold = 0.6;
    p.evolution.unaligned_keep = 0.3;
    p.evolution.add_weight = 0.25;
    p.evolution.modify_weight = 0.60;
    p.evolution.modify = ModifyRule::per_protein;
    p.novelty.self_neighbour = true;
  }
  return p;
}

std::vector<std::string> EvoParams::validate() const {
  std::vector<std::string> errors;
  const auto& e = evolution;
  const double w = e.delete_weight + e.add_weight + e.modify_weight;
  if (std::abs(w - 1.0) > 1e-9)
    errors.push_back(
        "evolution.delete_weight + add_weight + modify_weight must sum to 1 (they sum to " +
        std::to_string(w) + ")");
  if (e.coefficient_min > e.coefficient_max)
    errors.push_back("evolution.coefficient_min must not exceed evolution.coefficient_max");
  if (e.initial_regulatory > e.regulatory_cap)
    errors.push_back("evolution.initial_regulatory must not exceed evolution.regulatory_cap");
  if (e.tournament > e.population)
    errors.push_back("evolution.tournament must not exceed evolution.population");
  if (novelty.k >= e.population && novelty.k > 0 && e.population < 2)
    errors.push_back("novelty.k needs a population of at least 2");
  return errors;
}

}  // namespace benthic
