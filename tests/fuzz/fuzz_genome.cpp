// The genome readers: the project's JSON format and the 2016 program's GRN files (the shape is
// detected from the text), for both presets' worlds (9 and 10 inputs).
#include <string_view>

#include "engine/core/world_params.hpp"
#include "io/genome/genome_file.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const benthic::GrnParams grns[] = {
      benthic::world_params(benthic::Preset::paper).grn,
      benthic::world_params(benthic::Preset::original_2016).grn};
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const benthic::GrnParams& grn : grns) {
    try {
      const benthic::LoadedGenome loaded = benthic::read_genome(text, grn, "fuzz");
      // What was read must write and read back (the run files store genomes this way).
      benthic::genome_from_json(benthic::genome_to_json(loaded.genome), grn);
    } catch (const benthic::GenomeFileError&) {
    }
  }
  return 0;
}
