#include "io/job/job_params.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "evo/condition.hpp"
#include "io/job/toml_guard.hpp"

namespace benthic {
namespace {

// "nm0, nm1 or nm2": the novelty conditions of the table, for the message of an unknown one.
std::string novelty_names() {
  std::vector<std::string_view> names;
  for (const ConditionRow& row : condition_rows())
    if (row.novelty) names.push_back(row.name);
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  return text;
}

}  // namespace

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
  std::set<std::string> seen;
  // The name is stored in every file's attributes (a NUL would cut it) and printed on one line
  // (a tab is fine).
  for (const char c : experiment.name)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(c));
      errors.push_back("experiment.name holds the control character " + std::string(code) +
                       ": a name is one line of printable text");
      break;
    }
  if (invalid_utf8_offset(experiment.name)) errors.push_back("experiment.name is not UTF-8 text");
  if (experiment.conditions.empty()) errors.push_back("experiment.conditions must not be empty");
  for (const auto& c : experiment.conditions) {
    if (find_condition(c) == nullptr)
      errors.push_back("experiment.conditions: unknown condition \"" + c +
                       "\" (a novelty condition names its descriptor: " + novelty_names() +
                       "; valid: " + condition_names() + ")");
    if (!seen.insert(c).second)
      errors.push_back("experiment.conditions: \"" + c + "\" is listed twice");
  }
  // Set-up makes every run's files and generation 0 before the first evaluation, in one go.
  const std::int64_t runs = static_cast<std::int64_t>(experiment.conditions.size()) *
                            std::max(0, experiment.runs_per_condition);
  if (runs > kMaxRuns)
    errors.push_back("experiment: " + std::to_string(runs) +
                     " runs (conditions x runs_per_condition), at most " +
                     std::to_string(kMaxRuns) +
                     " in one experiment: split it into experiments with different "
                     "experiment.first_seed");
  else if (runs * evo.evolution.population > kMaxGenomesPerGeneration)
    errors.push_back("experiment: " + std::to_string(runs) + " runs of " +
                     std::to_string(evo.evolution.population) + " genomes are " +
                     std::to_string(runs * evo.evolution.population) +
                     " genomes per generation, at most " +
                     std::to_string(kMaxGenomesPerGeneration) +
                     " in one experiment: split it into experiments with different "
                     "experiment.first_seed");
  const bool novelty = std::any_of(
      experiment.conditions.begin(), experiment.conditions.end(),
      [](const std::string& c) { return find_condition(c) && find_condition(c)->novelty; });
  if (novelty && evo.novelty.k >= evo.evolution.population)
    errors.push_back("novelty.k must be smaller than evolution.population for novelty conditions");
  return errors;
}

}  // namespace benthic
