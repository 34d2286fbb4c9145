// The import of the 2016 program's GRN files (SPEC §10); see format_2016.hpp.
#include "io/genome/format_2016.hpp"

#include <algorithm>

namespace benthic {

namespace {

using nlohmann::json;

// The checks, and this format's reading on top of them.
struct Original2016Reader : GenomeChecks {
  LoadedGenome read(const json& doc) const {
    const json& proteins = required(doc, "proteins", kTopLevel);
    if (!proteins.is_object())
      fail("\"proteins\" must be an object {\"input\", \"regul\", \"output\"}, found " +
           std::string(proteins.type_name()));
    only_keys(proteins, {"input", "regul", "output"}, "\"proteins\"");
    const json& params = required(doc, "params", kTopLevel);
    if (!params.is_array() || params.size() != 2)
      fail("\"params\" must be [beta, delta], found " + params.dump());

    LoadedGenome loaded;
    loaded.format = GenomeFormat::original_2016;
    Genome& g = loaded.genome;
    g.beta = read_coefficient(params[0], "beta (\"params\"[0])");
    g.delta = read_coefficient(params[1], "delta (\"params\"[1])");
    g.inputs = assemble_inputs(
        read_fixed_map(proteins, "input", names_of(kInputNames, kMaxInputs), "input"),
        loaded.warnings);
    g.outputs = assemble_outputs(
        read_fixed_map(proteins, "output", names_of(kOutputNames, kOutputs), "output"));
    if (const auto regul = proteins.find("regul");
        regul != proteins.end() && (regul->is_object() || regul->is_array()))
      check_regulatory_count(regul->size());
    g.regulatory = read_regulatory_map(proteins);
    return loaded;
  }

 private:
  // {"coords": [id, enh, inh], "c": .., "pc": ..}; the concentrations are ignored.
  Protein read_coords(const json& entry, const std::string& where) const {
    if (!entry.is_object()) fail(where + " must be an object {\"coords\": [id, enh, inh], ...}");
    const json& coords = required(entry, "coords", where);
    if (!coords.is_array() || coords.size() != 3)
      fail(where + " \"coords\" must be [id, enh, inh], found " + coords.dump());
    return {read_tag(coords[0], where + " id"), read_tag(coords[1], where + " enh"),
            read_tag(coords[2], where + " inh")};
  }

  const json& protein_map(const json& proteins, const std::string& type) const {
    const json& map = required(proteins, type, "\"proteins\"");
    if (!map.is_object())
      fail("\"proteins\".\"" + type + "\" must be an object of named proteins, found " +
           map.type_name());
    return map;
  }

  std::map<std::string, Protein> read_fixed_map(const json& proteins, const std::string& type,
                                                const std::vector<std::string>& known,
                                                const std::string& kind) const {
    std::map<std::string, Protein> named;
    for (const auto& [name, entry] : protein_map(proteins, type).items())
      add_named(named, name, read_coords(entry, kind + " " + in_quotes(name)), known, kind);
    return named;
  }

  // r0, r1, ... in numeric order (r10 after r9), whatever the file's key order.
  std::vector<Protein> read_regulatory_map(const json& proteins) const {
    const json& regul = required(proteins, "regul", "\"proteins\"");
    if (regul.is_null()) return {};
    if (!regul.is_object())
      fail("\"proteins\".\"regul\" must be null or an object of named proteins, found " +
           std::string(regul.type_name()));
    std::map<unsigned long, Protein> numbered;
    for (const auto& [name, entry] : regul.items()) {
      const bool well_formed =
          name.size() > 1 && name.size() < 10 && name[0] == 'r' &&
          std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!well_formed) fail("regulatory protein " + in_quotes(name) + " is not named r0, r1, ...");
      const Protein p = read_coords(entry, "regulatory protein " + in_quotes(name));
      if (!numbered.emplace(std::stoul(name.substr(1)), p).second)
        fail("regulatory protein " + in_quotes(name) + " repeats the number of another");
    }
    std::vector<Protein> list;
    for (const auto& [number, p] : numbered) list.push_back(p);
    return list;
  }
};

}  // namespace

LoadedGenome read_original_2016(const json& doc, const GenomeChecks& checks) {
  return Original2016Reader{checks}.read(doc);
}

}  // namespace benthic
