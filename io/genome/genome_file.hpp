// Genome files: the project's human-readable JSON genome format and the import of the 2016
// program's GRN files (SPEC.md §10). The format is documented field by field in
// docs/genome-file.md.
//
// The API of io/genome/: genome_file.cpp detects the format and reads and writes files,
// benthic_format.cpp reads and writes the project's format, format_2016.cpp imports the 2016
// one, and genome_checks holds the checks both readers share.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"

namespace benthic {

// Every problem with a genome file or text; what() names the file (or "genome JSON") and the
// problem: "genome file 'best.json': input 'cn1' is missing".
class GenomeFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::string_view kGenomeFormatName = "benthic-genome";
inline constexpr int kGenomeFormatVersion = 1;

// What a genome file may hold: beta and delta within the widest range evolution can be set to
// draw them in (evolution.coefficient_min/max), and at most as many regulatory proteins as the
// largest evolution.regulatory_cap (more only make the GRN step slower, for the whole budget).
inline constexpr double kMinGenomeCoefficient = 0.0;
inline constexpr double kMaxGenomeCoefficient = 100.0;
inline constexpr std::size_t kMaxRegulatoryProteins = 10000;

enum class GenomeFormat { benthic, original_2016 };

struct LoadedGenome {
  Genome genome;
  GenomeFormat format = GenomeFormat::benthic;
  nlohmann::json origin;              // a benthic file's free "origin" metadata, else null
  std::vector<std::string> warnings;  // what the import changed (a dropped bias input)
};

// The genome in the project's format (version kGenomeFormatVersion), one protein per line, with
// `origin` (any JSON value; null leaves it out) as free metadata. Doubles are written so that
// they read back to the same bits. Throws GenomeFileError for a genome that cannot be written
// (wrong input or output count, beta or delta not finite).
std::string genome_to_json(const Genome& genome, const nlohmann::json& origin = nullptr);

// Reads either format, detected from the JSON's shape, for a world with `params` (its input
// count and tag precision). A bias input the preset does not have is dropped with a warning; a
// missing one is an error. `source` names the text in messages, e.g. "genome file 'x.json'".
LoadedGenome read_genome(std::string_view text, const GrnParams& params, std::string_view source);

// The inverse of genome_to_json for text that must come back unchanged: like read_genome, but
// what would be a warning (a dropped input) is an error too.
Genome genome_from_json(std::string_view text, const GrnParams& params);

// read_genome on a file's contents; an unreadable file is a GenomeFileError too.
LoadedGenome load_genome(const std::filesystem::path& path, const GrnParams& params);

// Writes genome_to_json(genome, origin) to `path`.
void save_genome(const std::filesystem::path& path, const Genome& genome,
                 const nlohmann::json& origin = nullptr);

}  // namespace benthic
