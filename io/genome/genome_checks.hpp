// The checks both genome formats' readers share (GenomeChecks: a required key, only known keys, a
// tag, a coefficient, the named inputs and outputs, the regulatory count), every failure thrown
// as a GenomeFileError "<source>: <problem>", and the small text helpers of their messages.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"
#include "io/genome/genome_file.hpp"

namespace benthic {

// The first `count` of a table of names (kInputNames, kOutputNames).
std::vector<std::string> names_of(const auto& names, std::size_t count) {
  return {names.begin(), names.begin() + static_cast<std::ptrdiff_t>(count)};
}

// 'name', quoted as messages quote names.
std::string in_quotes(std::string_view s);

// The shortest decimal text that reads back to the same double (nlohmann's Grisu2 writer).
std::string number_text(double x);

// What a reader of one document checks, for a world with `params`; `source` names the document
// in messages.
class GenomeChecks {
 public:
  GenomeChecks(const GrnParams& params, std::string_view source)
      : params_(params), source_(source) {}

  // `where` names the object a key belongs to; kTopLevel for the document itself.
  static constexpr const char* kTopLevel = "";
  static std::string located(const std::string& where) { return where.empty() ? "" : where + ": "; }

  [[noreturn]] void fail(const std::string& problem) const;

  const nlohmann::json& required(const nlohmann::json& object, const std::string& key,
                                 const std::string& where) const;

  void only_keys(const nlohmann::json& object, const std::vector<std::string>& keys,
                 const std::string& where) const;

  int read_tag(const nlohmann::json& value, const std::string& what) const;

  double read_coefficient(const nlohmann::json& value, const std::string& what) const;

  void check_regulatory_count(std::size_t count) const;

  // The fixed inputs, from a name -> protein map, in `Input` order, with the bias handled as the
  // preset says.
  std::vector<Protein> assemble_inputs(const std::map<std::string, Protein>& named,
                                       std::vector<std::string>& warnings) const;

  std::vector<Protein> assemble_outputs(const std::map<std::string, Protein>& named) const;

  // Adds a named fixed protein, refusing unknown and repeated names.
  void add_named(std::map<std::string, Protein>& named, const std::string& name,
                 const Protein& protein, const std::vector<std::string>& known,
                 const std::string& kind) const;

 protected:
  const GrnParams& params_;
  std::string source_;
};

}  // namespace benthic
