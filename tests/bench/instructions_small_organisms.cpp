// Instruction count of 40 whole evaluations of small organisms (where the per-step costs that do
// not scale with the cells, such as the 200 nutrient sources, dominate), for callgrind:
//   valgrind --tool=callgrind build/release/tests/bench/instructions_small_organisms
// The first 40 paper draws of RandomStream(1, test) that stay small under model revision 2: at
// most 8 cells (the growers among the first 200 draws, 11, 31, 34, 63, 81, 92, 95, 116 and 166,
// reach 346-1007 cells; only the first three come before the 40th small draw). Until model
// revision 1 the growers were 9, 31, 34, 95, 108 and 166. docs/benchmarks.md records the counts.
#include <cstdio>

#include "engine/grn/random_genome.hpp"
#include "engine/world/simulate.hpp"

int main() {
  using namespace benthic;
  const WorldParams params = world_params(Preset::paper);
  RandomStream stream(1, Purpose::test);
  long steps = 0;
  int evaluated = 0;
  for (int draw = 0; evaluated < 40; ++draw) {
    const Genome genome = random_genome(params.grn, RandomGenomeShape{}, stream);
    if (draw == 11 || draw == 31 || draw == 34) continue;
    steps += simulate(params, genome).steps;
    ++evaluated;
  }
  std::printf("%d evaluations, %ld steps\n", evaluated, steps);
}
