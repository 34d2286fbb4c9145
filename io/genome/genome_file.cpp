// Reading and writing genome files: the format detected from the JSON's shape (after refusing an
// HDF5 file, an empty one, invalid JSON and a key repeated in one object), the file's reading and
// writing. The formats themselves are benthic_format.cpp and format_2016.cpp.
#include "io/genome/genome_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>

#include "io/genome/benthic_format.hpp"
#include "io/genome/format_2016.hpp"
#include "io/genome/genome_checks.hpp"

namespace benthic {

namespace {

using nlohmann::json;

constexpr std::string_view kHdf5Signature{"\x89HDF\r\n\x1a\n", 8};

// HDF5 puts its signature at offset 0, or after a user block of 512, 1024, 2048, ... bytes.
bool looks_like_hdf5(std::string_view text) {
  for (std::size_t offset = 0; offset + kHdf5Signature.size() <= text.size();
       offset = offset == 0 ? 512 : offset * 2)
    if (text.substr(offset, kHdf5Signature.size()) == kHdf5Signature) return true;
  return false;
}

// Reads one document of either format; every problem is thrown as "<source>: <problem>".
class GenomeReader : GenomeChecks {
 public:
  using GenomeChecks::GenomeChecks;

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
    if (doc.contains("format")) return read_benthic(doc, *this);
    if (doc.contains("proteins") || doc.contains("params")) return read_original_2016(doc, *this);
    fail("JSON of another shape (" + shapes() + ")");
  }

 private:
  static std::string shapes() {
    return "a genome file has \"format\": \"benthic-genome\", a 2016 GRN file has \"proteins\" "
           "and \"params\"";
  }
};

}  // namespace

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
