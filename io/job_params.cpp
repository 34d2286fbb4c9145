#include "io/job_params.hpp"

#include <algorithm>
#include <set>

namespace benthic {

JobParams job_params(Preset preset) {
  JobParams p;
  p.preset = preset;
  p.world = world_params(preset);
  p.evo = evo_params(preset);
  if (preset == Preset::original_2016) p.experiment.name = "original-2016";
  return p;
}

std::vector<std::string> JobParams::validate() const {
  std::vector<std::string> errors = world.validate();
  for (auto& e : evo.validate()) errors.push_back(std::move(e));
  static const std::set<std::string> known{"survival", "nm0", "nm1", "nm2"};
  std::set<std::string> seen;
  if (experiment.conditions.empty()) errors.push_back("experiment.conditions must not be empty");
  for (const auto& c : experiment.conditions) {
    if (!known.count(c))
      errors.push_back("experiment.conditions: unknown condition \"" + c +
                       "\" (a novelty condition names its descriptor: nm0, nm1 or nm2; "
                       "valid: survival, nm0, nm1, nm2)");
    if (!seen.insert(c).second)
      errors.push_back("experiment.conditions: \"" + c + "\" is listed twice");
  }
  const bool novelty = std::any_of(experiment.conditions.begin(), experiment.conditions.end(),
                                   [](const std::string& c) { return c.rfind("nm", 0) == 0; });
  if (novelty && evo.novelty.k >= evo.evolution.population)
    errors.push_back("novelty.k must be smaller than evolution.population for novelty conditions");
  return errors;
}

}  // namespace benthic
