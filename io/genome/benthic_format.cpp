// The project's own genome format: the reader of a parsed document, and genome_to_json, its
// writer (one protein per line, doubles that read back to the same bits).
#include "io/genome/benthic_format.hpp"

#include <cmath>
#include <cstdint>

namespace benthic {

namespace {

using nlohmann::json;

// The checks, and this format's reading on top of them.
struct BenthicReader : GenomeChecks {
  LoadedGenome read(const json& doc) const {
    const json& format = doc["format"];
    if (!format.is_string() || format.get<std::string>() != kGenomeFormatName)
      fail("unknown \"format\" " + format.dump() + ": expected \"" +
           std::string(kGenomeFormatName) + "\"");
    only_keys(doc,
              {"format", "version", "beta", "delta", "inputs", "outputs", "regulatory", "origin"},
              kTopLevel);
    const json& version = required(doc, "version", kTopLevel);
    if (!version.is_number_integer())
      fail("\"version\" must be an integer, found " + version.dump());
    if (version.get<std::int64_t>() != kGenomeFormatVersion)
      fail("format version " + version.dump() + " is not supported (this program reads version " +
           std::to_string(kGenomeFormatVersion) + ")");

    LoadedGenome loaded;
    loaded.format = GenomeFormat::benthic;
    Genome& g = loaded.genome;
    g.beta = read_coefficient(required(doc, "beta", kTopLevel), "\"beta\"");
    g.delta = read_coefficient(required(doc, "delta", kTopLevel), "\"delta\"");
    g.inputs =
        assemble_inputs(read_named_list(doc, "inputs", names_of(kInputNames, kMaxInputs), "input"),
                        loaded.warnings);
    g.outputs = assemble_outputs(
        read_named_list(doc, "outputs", names_of(kOutputNames, kOutputs), "output"));
    const json& regulatory = required_array(doc, "regulatory");
    check_regulatory_count(regulatory.size());
    for (std::size_t i = 0; i < regulatory.size(); ++i) {
      const std::string where = "regulatory[" + std::to_string(i) + "]";
      g.regulatory.push_back(read_tagged_protein(regulatory[i], where));
      if (regulatory[i].contains("name")) entry_name(regulatory[i], where);  // must be a string
    }
    if (const auto origin = doc.find("origin"); origin != doc.end()) loaded.origin = *origin;
    return loaded;
  }

 private:
  void require_protein_object(const json& entry, const std::string& where) const {
    if (!entry.is_object())
      fail(where + " must be an object {\"name\", \"id\", \"enh\", \"inh\"}, found " +
           entry.dump());
  }

  // {"name": .., "id": .., "enh": .., "inh": ..}; the name is optional for regulatory proteins.
  Protein read_tagged_protein(const json& entry, const std::string& where) const {
    require_protein_object(entry, where);
    only_keys(entry, {"name", "id", "enh", "inh"}, where);
    Protein p;
    p.id = read_tag(required(entry, "id", where), where + " \"id\"");
    p.enh = read_tag(required(entry, "enh", where), where + " \"enh\"");
    p.inh = read_tag(required(entry, "inh", where), where + " \"inh\"");
    return p;
  }

  std::string entry_name(const json& entry, const std::string& where) const {
    const json& name = required(entry, "name", where);
    if (!name.is_string()) fail(where + " \"name\" must be a string, found " + name.dump());
    return name.get<std::string>();
  }

  const json& required_array(const json& doc, const std::string& key) const {
    const json& list = required(doc, key, kTopLevel);
    if (!list.is_array()) fail("\"" + key + "\" must be an array, found " + list.type_name());
    return list;
  }

  std::map<std::string, Protein> read_named_list(const json& doc, const std::string& key,
                                                 const std::vector<std::string>& known,
                                                 const std::string& kind) const {
    std::map<std::string, Protein> named;
    const json& list = required_array(doc, key);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = key + "[" + std::to_string(i) + "]";
      require_protein_object(list[i], where);
      const std::string name = entry_name(list[i], where);
      add_named(named, name, read_tagged_protein(list[i], kind + " " + in_quotes(name)), known,
                kind);
    }
    return named;
  }
};

// ---- Writing. ----

std::string regulatory_name(std::size_t index) {
  std::string name = "r";  // built in two steps: "r" + to_string trips GCC 12's -Wrestrict
  name += std::to_string(index);
  return name;
}

std::string protein_line(std::string_view name, const Protein& p) {
  return "{\"name\": \"" + std::string(name) + "\", \"id\": " + std::to_string(p.id) +
         ", \"enh\": " + std::to_string(p.enh) + ", \"inh\": " + std::to_string(p.inh) + "}";
}

std::string protein_array(const std::vector<std::string>& lines) {
  if (lines.empty()) return "[]";
  std::string out = "[\n";
  for (std::size_t i = 0; i < lines.size(); ++i)
    out += "    " + lines[i] + (i + 1 < lines.size() ? ",\n" : "\n");
  return out + "  ]";
}

}  // namespace

LoadedGenome read_benthic(const json& doc, const GenomeChecks& checks) {
  return BenthicReader{checks}.read(doc);
}

std::string genome_to_json(const Genome& genome, const nlohmann::json& origin) {
  if (genome.inputs.size() != kMaxInputs && genome.inputs.size() != kMaxInputs - 1)
    throw GenomeFileError("cannot write a genome with " + std::to_string(genome.inputs.size()) +
                          " inputs (9 or 10)");
  if (genome.outputs.size() != kOutputs)
    throw GenomeFileError("cannot write a genome with " + std::to_string(genome.outputs.size()) +
                          " outputs (" + std::to_string(kOutputs) + ")");
  if (!std::isfinite(genome.beta) || !std::isfinite(genome.delta))
    throw GenomeFileError("cannot write a genome whose beta or delta is not finite");

  std::vector<std::string> inputs, outputs, regulatory;
  for (std::size_t i = 0; i < genome.inputs.size(); ++i)
    inputs.push_back(protein_line(kInputNames[i], genome.inputs[i]));
  for (std::size_t i = 0; i < genome.outputs.size(); ++i)
    outputs.push_back(protein_line(kOutputNames[i], genome.outputs[i]));
  for (std::size_t i = 0; i < genome.regulatory.size(); ++i)
    regulatory.push_back(protein_line(regulatory_name(i), genome.regulatory[i]));

  std::string out = "{\n";
  out += "  \"format\": \"" + std::string(kGenomeFormatName) + "\",\n";
  out += "  \"version\": " + std::to_string(kGenomeFormatVersion) + ",\n";
  out += "  \"beta\": " + number_text(genome.beta) + ",\n";
  out += "  \"delta\": " + number_text(genome.delta) + ",\n";
  out += "  \"inputs\": " + protein_array(inputs) + ",\n";
  out += "  \"outputs\": " + protein_array(outputs) + ",\n";
  out += "  \"regulatory\": " + protein_array(regulatory);
  if (!origin.is_null()) {
    std::string nested = origin.dump(2);
    for (std::size_t at = nested.find('\n'); at != std::string::npos;
         at = nested.find('\n', at + 3))
      nested.replace(at, 1, "\n  ");
    out += ",\n  \"origin\": " + nested;
  }
  return out + "\n}\n";
}

}  // namespace benthic
