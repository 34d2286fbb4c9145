// The project's own genome format ("format": "benthic-genome", docs/genome-file.md): reading a
// parsed document here; writing is genome_to_json (declared in io/genome/genome_file.hpp,
// defined in benthic_format.cpp beside the reader).
#pragma once

#include <nlohmann/json.hpp>

#include "io/genome/genome_checks.hpp"
#include "io/genome/genome_file.hpp"

namespace benthic {

// A document that has a "format" key, read with `checks`; throws GenomeFileError.
LoadedGenome read_benthic(const nlohmann::json& doc, const GenomeChecks& checks);

}  // namespace benthic
