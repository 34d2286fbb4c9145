#include "io/genome_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "io/job/key_suggest.hpp"

namespace benthic {

namespace {

using nlohmann::json;

constexpr std::string_view kHdf5Signature{"\x89HDF\r\n\x1a\n", 8};

std::vector<std::string> names_of(const auto& names, std::size_t count) {
  return {names.begin(), names.begin() + static_cast<std::ptrdiff_t>(count)};
}

std::string in_quotes(std::string_view s) {
  // Appended, not `"'" + std::string(s)`: GCC 12 warns about that wrongly (-Wrestrict) once
  // inlined.
  std::string quoted(1, '\'');
  return quoted.append(s).append(1, '\'');
}

std::string suggestion(std::string_view name, const std::vector<std::string>& candidates) {
  const std::optional<std::string> close = closest_name(name, candidates);
  return close ? " (did you mean " + in_quotes(*close) + "?)" : "";
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// HDF5 puts its signature at offset 0, or after a user block of 512, 1024, 2048, ... bytes.
bool looks_like_hdf5(std::string_view text) {
  for (std::size_t offset = 0; offset + kHdf5Signature.size() <= text.size();
       offset = offset == 0 ? 512 : offset * 2)
    if (text.substr(offset, kHdf5Signature.size()) == kHdf5Signature) return true;
  return false;
}

std::string number_text(double x);

// Reads one document of either format; every problem is thrown as "<source>: <problem>".
class GenomeReader {
 public:
  GenomeReader(const GrnParams& params, std::string_view source)
      : params_(params), source_(source) {}

  LoadedGenome read(std::string_view text) const {
    if (looks_like_hdf5(text))
      fail(
          "this is an HDF5 file, not a genome file (genome files are JSON, see "
          "docs/genome-file.md)");
    if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(c & 0xff); }))
      fail("the file is empty: expected a JSON genome");
    json doc;
    std::optional<std::string> duplicate;  // the first key repeated within one object
    std::vector<std::vector<std::string>> keys_of_open_objects;
    const json::parser_callback_t note_duplicates = [&](int, json::parse_event_t event,
                                                        json& parsed) {
      if (event == json::parse_event_t::object_start) {
        keys_of_open_objects.emplace_back();
      } else if (event == json::parse_event_t::object_end) {
        if (!keys_of_open_objects.empty()) keys_of_open_objects.pop_back();
      } else if (event == json::parse_event_t::key && !keys_of_open_objects.empty()) {
        auto& keys = keys_of_open_objects.back();
        const std::string& key = parsed.get_ref<const std::string&>();
        if (!duplicate && std::find(keys.begin(), keys.end(), key) != keys.end()) duplicate = key;
        keys.push_back(key);
      }
      return true;
    };
    try {
      doc = json::parse(text, note_duplicates);
    } catch (const json::exception& e) {  // a parse error, or a number overflow (1e999)
      const std::string what = e.what();  // "[json.exception.parse_error.101] parse error at ..."
      const std::size_t prefix_end = what.find("] ");
      fail("not valid JSON: " +
           (prefix_end == std::string::npos ? what : what.substr(prefix_end + 2)));
    }
    if (duplicate)
      fail("the key " + in_quotes(*duplicate) +
           " appears twice in one object: which one is meant? (no value is silently dropped)");
    if (!doc.is_object())
      fail("expected a JSON object, found " + std::string(doc.type_name()) + " (" + shapes() + ")");
    if (doc.contains("format")) return read_benthic(doc);
    if (doc.contains("proteins") || doc.contains("params")) return read_original_2016(doc);
    fail("JSON of another shape (" + shapes() + ")");
  }

 private:
  static std::string shapes() {
    return "a genome file has \"format\": \"benthic-genome\", a 2016 GRN file has \"proteins\" "
           "and \"params\"";
  }

  // `where` names the object a key belongs to; kTopLevel for the document itself.
  static constexpr const char* kTopLevel = "";
  static std::string located(const std::string& where) { return where.empty() ? "" : where + ": "; }

  [[noreturn]] void fail(const std::string& problem) const {
    throw GenomeFileError(source_ + ": " + problem);
  }

  const json& required(const json& object, const std::string& key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(located(where) + "\"" + key + "\" is missing");
    return *it;
  }

  void only_keys(const json& object, const std::vector<std::string>& keys,
                 const std::string& where) const {
    for (const auto& [key, value] : object.items())
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        fail(located(where) + "unknown key " + in_quotes(key) + suggestion(key, keys) +
             "; known keys: " + listed(keys));
  }

  int read_tag(const json& value, const std::string& what) const {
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

  double read_coefficient(const json& value, const std::string& what) const {
    if (!value.is_number()) fail(what + " must be a number, found " + value.dump());
    const double x = value.get<double>();  // finite: the parser refuses numbers that overflow
    if (!(x >= kMinGenomeCoefficient && x <= kMaxGenomeCoefficient))
      fail(what + " is " + value.dump() + ", outside [" + number_text(kMinGenomeCoefficient) +
           ", " + number_text(kMaxGenomeCoefficient) +
           "] (the widest range evolution.coefficient_min and coefficient_max allow)");
    return x;
  }

  void check_regulatory_count(std::size_t count) const {
    if (count > kMaxRegulatoryProteins)
      fail(std::to_string(count) + " regulatory proteins, at most " +
           std::to_string(kMaxRegulatoryProteins) +
           " (the largest evolution.regulatory_cap; evolution keeps at most regulatory_cap, 50 "
           "by default)");
  }

  // The fixed inputs, from a name -> protein map, in `Input` order, with the bias handled as the
  // preset says.
  std::vector<Protein> assemble_inputs(const std::map<std::string, Protein>& named,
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

  std::vector<Protein> assemble_outputs(const std::map<std::string, Protein>& named) const {
    std::vector<Protein> outputs;
    for (std::string_view name : kOutputNames) {
      const auto it = named.find(std::string(name));
      if (it == named.end()) fail("output " + in_quotes(name) + " is missing");
      outputs.push_back(it->second);
    }
    return outputs;
  }

  // Adds a named fixed protein, refusing unknown and repeated names.
  void add_named(std::map<std::string, Protein>& named, const std::string& name,
                 const Protein& protein, const std::vector<std::string>& known,
                 const std::string& kind) const {
    if (std::find(known.begin(), known.end(), name) == known.end())
      fail("unknown " + kind + " " + in_quotes(name) + suggestion(name, known) + "; " + kind +
           "s are " + listed(known));
    if (!named.emplace(name, protein).second) fail(kind + " " + in_quotes(name) + " appears twice");
  }

  // ---- The project's format. ----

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

  LoadedGenome read_benthic(const json& doc) const {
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

  // ---- The 2016 program's format (SPEC §10). ----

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

  LoadedGenome read_original_2016(const json& doc) const {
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

  const GrnParams& params_;
  std::string source_;
};

// ---- Writing. ----

// The shortest decimal text that reads back to the same double (nlohmann's Grisu2 writer).
std::string number_text(double x) {
  return json(x).dump();
}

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

LoadedGenome read_genome(std::string_view text, const GrnParams& params, std::string_view source) {
  return GenomeReader(params, source).read(text);
}

Genome genome_from_json(std::string_view text, const GrnParams& params) {
  LoadedGenome loaded = read_genome(text, params, "genome JSON");
  if (!loaded.warnings.empty())
    throw GenomeFileError(loaded.warnings.front() + "; refused, as the genome would change");
  return std::move(loaded.genome);
}

LoadedGenome load_genome(const std::filesystem::path& path, const GrnParams& params) {
  const std::string source = "genome file " + in_quotes(path.string());
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw GenomeFileError(source + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GenomeFileError(source + ": cannot be opened (missing or unreadable)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw GenomeFileError(source + ": read failed");
  return read_genome(text.str(), params, source);
}

void save_genome(const std::filesystem::path& path, const Genome& genome,
                 const nlohmann::json& origin) {
  const std::string text = genome_to_json(genome, origin);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw GenomeFileError("genome file " + in_quotes(path.string()) + ": cannot be created");
  out << text;
  out.close();
  if (!out) throw GenomeFileError("genome file " + in_quotes(path.string()) + ": write failed");
}

}  // namespace benthic
