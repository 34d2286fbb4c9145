// Instruction count of whole evaluations of a quiescent seed: one cell that never divides and
// draws no random number, 6,251 steps until its light runs out, where a step's cost is almost all
// the world's fixed cost. For callgrind:
//   valgrind --tool=callgrind build/release/tests/bench/instructions_quiescent_seed [WORLD]
// WORLD `original-2016`: the 2016 program's quiescent seed,
// tests/data/reference-2016/quiescent.dna, in its own preset (in the paper preset that genome
// divides). WORLD `paper`: the paper preset's first quiescent genome among the draws of
// RandomStream(1, test) (draw 5). Both when no WORLD is given. docs/benchmarks.md records the
// counts.
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/grn/random_genome.hpp"
#include "engine/world/simulate.hpp"
#include "io/genome/genome_file.hpp"

int main(int argc, char** argv) {
  using namespace benthic;
  const std::string world = argc > 1 ? argv[1] : "both";
  if (world == "original-2016" || world == "both") {
    const WorldParams params = world_params(Preset::original_2016);
    const auto path = std::filesystem::path(__FILE__).parent_path() / ".." / "data" /
                      "reference-2016" / "quiescent.dna";
    const SimulationResult r = simulate(params, load_genome(path, params.grn).genome);
    std::printf("original-2016, quiescent.dna: %d steps, %d cells at most\n", r.steps, r.max_cells);
  }
  if (world == "paper" || world == "both") {
    const WorldParams params = world_params(Preset::paper);
    RandomStream stream(1, Purpose::test);
    Genome genome;
    for (int draw = 0; draw <= 5; ++draw)
      genome = random_genome(params.grn, RandomGenomeShape{}, stream);
    const SimulationResult r = simulate(params, genome);
    std::printf("paper, draw 5: %d steps, %d cells at most\n", r.steps, r.max_cells);
  }
}
