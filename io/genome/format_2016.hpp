// The import of the 2016 program's GRN files (SPEC §10): {"proteins": {"input", "regul",
// "output"}, "params": [beta, delta]}, read from a parsed document.
#pragma once

#include <nlohmann/json.hpp>

#include "io/genome/genome_checks.hpp"
#include "io/genome/genome_file.hpp"

namespace benthic {

// A document that has a "proteins" or a "params" key, read with `checks`; throws
// GenomeFileError.
LoadedGenome read_original_2016(const nlohmann::json& doc, const GenomeChecks& checks);

}  // namespace benthic
