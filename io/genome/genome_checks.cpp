// The checks both genome formats' readers share; see genome_checks.hpp.
#include "io/genome/genome_checks.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "io/job/key_suggest.hpp"

namespace benthic {

namespace {

using nlohmann::json;

std::string suggestion(std::string_view name, const std::vector<std::string>& candidates) {
  const std::optional<std::string> close = closest_name(name, candidates);
  return close ? " (did you mean " + in_quotes(*close) + "?)" : "";
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string in_quotes(std::string_view s) {
  // Appended, not `"'" + std::string(s)`: GCC 12 warns about that wrongly (-Wrestrict) once
  // inlined.
  std::string quoted(1, '\'');
  return quoted.append(s).append(1, '\'');
}

std::string number_text(double x) {
  return json(x).dump();
}

void GenomeChecks::fail(const std::string& problem) const {
  throw GenomeFileError(source_ + ": " + problem);
}

const json& GenomeChecks::required(const json& object, const std::string& key,
                                   const std::string& where) const {
  const auto it = object.find(key);
  if (it == object.end()) fail(located(where) + "\"" + key + "\" is missing");
  return *it;
}

void GenomeChecks::only_keys(const json& object, const std::vector<std::string>& keys,
                             const std::string& where) const {
  for (const auto& [key, value] : object.items())
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      fail(located(where) + "unknown key " + in_quotes(key) + suggestion(key, keys) +
           "; known keys: " + listed(keys));
}

int GenomeChecks::read_tag(const json& value, const std::string& what) const {
  if (!value.is_number())
    fail(what + " must be an integer in [0, " + std::to_string(params_.precision) + "], found " +
         value.type_name());
  const double x = value.get<double>();
  if (x != std::floor(x)) fail(what + " must be an integer, found " + value.dump());
  if (x < 0 || x > params_.precision)
    fail(what + " is " + value.dump() + ", outside [0, " + std::to_string(params_.precision) +
         "] (grn.precision)");
  return static_cast<int>(x);
}

double GenomeChecks::read_coefficient(const json& value, const std::string& what) const {
  if (!value.is_number()) fail(what + " must be a number, found " + value.dump());
  const double x = value.get<double>();  // finite: the parser refuses numbers that overflow
  if (!(x >= kMinGenomeCoefficient && x <= kMaxGenomeCoefficient))
    fail(what + " is " + value.dump() + ", outside [" + number_text(kMinGenomeCoefficient) + ", " +
         number_text(kMaxGenomeCoefficient) +
         "] (the widest range evolution.coefficient_min and coefficient_max allow)");
  return x;
}

void GenomeChecks::check_regulatory_count(std::size_t count) const {
  if (count > kMaxRegulatoryProteins)
    fail(std::to_string(count) + " regulatory proteins, at most " +
         std::to_string(kMaxRegulatoryProteins) +
         " (the largest evolution.regulatory_cap; evolution keeps at most regulatory_cap, 50 "
         "by default)");
}

std::vector<Protein> GenomeChecks::assemble_inputs(const std::map<std::string, Protein>& named,
                                                   std::vector<std::string>& warnings) const {
  std::vector<Protein> inputs;
  for (int i = 0; i < static_cast<int>(Input::bias); ++i) {
    const auto it = named.find(std::string(kInputNames[i]));
    if (it == named.end()) fail("input " + in_quotes(kInputNames[i]) + " is missing");
    inputs.push_back(it->second);
  }
  const auto bias = named.find(std::string(kInputNames[static_cast<int>(Input::bias)]));
  if (params_.bias_input) {
    if (bias == named.end())
      fail(
          "input 'bias' is missing, and this world has 10 inputs (grn.bias_input = true); a "
          "genome without the bias runs with grn.bias_input = false");
    inputs.push_back(bias->second);
  } else if (bias != named.end()) {
    warnings.push_back(source_ +
                       ": the bias input was dropped: this world has 9 inputs "
                       "(grn.bias_input = false)");
  }
  return inputs;
}

std::vector<Protein> GenomeChecks::assemble_outputs(
    const std::map<std::string, Protein>& named) const {
  std::vector<Protein> outputs;
  for (std::string_view name : kOutputNames) {
    const auto it = named.find(std::string(name));
    if (it == named.end()) fail("output " + in_quotes(name) + " is missing");
    outputs.push_back(it->second);
  }
  return outputs;
}

void GenomeChecks::add_named(std::map<std::string, Protein>& named, const std::string& name,
                             const Protein& protein, const std::vector<std::string>& known,
                             const std::string& kind) const {
  if (std::find(known.begin(), known.end(), name) == known.end())
    fail("unknown " + kind + " " + in_quotes(name) + suggestion(name, known) + "; " + kind +
         "s are " + listed(known));
  if (!named.emplace(name, protein).second) fail(kind + " " + in_quotes(name) + " appears twice");
}

}  // namespace benthic
