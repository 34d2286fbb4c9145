// Instruction count of 20 world steps at about 1000 cells, for valgrind's callgrind (repeatable
// on a machine whose speed drifts, unlike time):
//   valgrind --tool=callgrind --instr-atstart=no build/release/tests/bench/instructions_world_step
// Draw 31 of RandomStream(1, test) (= tests/data/genomes/grower_thousand.json) is grown to 1000
// cells uninstrumented, then the 20 steps are bracketed for callgrind. docs/benchmarks.md records
// the counts.
#include <cstdio>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else  // without valgrind's headers the whole run is counted (the growth included)
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "engine/grn/random_genome.hpp"
#include "engine/world/world.hpp"

int main() {
  using namespace benthic;
  const WorldParams params = world_params(Preset::paper);
  RandomStream stream(1, Purpose::test);
  Genome genome;
  for (int i = 0; i <= 31; ++i) genome = random_genome(params.grn, RandomGenomeShape{}, stream);
  World world(params, genome);
  while (world.cell_count() < 1000) world.step();
  std::size_t cell_steps = 0;
  CALLGRIND_START_INSTRUMENTATION;
  for (int step = 0; step < 20; ++step) {
    cell_steps += world.cell_count();
    world.step();
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("20 steps from %d cells: %zu cell-steps, %zu cells at the end\n", 1000, cell_steps,
              world.cell_count());
}
