// Benchmark of the whole world step (issue "Engine: the sea world"): ns per cell-step of
// the world step (sensing, energy, morphogens, GRN, physics, behaviour) with a real organism of
// about 250, 500 and 1000 cells. Goal: <= 600 ns per cell-step at 1000 cells (at least <= 1500).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "engine/world/world.hpp"
#include "io/genome/genome_file.hpp"

namespace benthic {
namespace {

// tests/data/genomes/grower_thousand.json: a random genome that grows past 1000 cells by t = 35
// in the paper's world. Benchmarks have no source-dir definition; this file's path locates it.
Genome grower(const GrnParams& grn) {
  const auto path = std::filesystem::path(__FILE__).parent_path() / ".." / "data" / "genomes" /
                    "grower_thousand.json";
  return load_genome(path, grn).genome;
}

// The grower's world when it first has at least 250, 500 and 1000 cells: one growth (seconds),
// done once and only read afterwards, so that the benchmark can run for as long as asked.
const World& grown_world(int cells) {
  static const std::map<int, World> worlds = [] {
    const WorldParams params = world_params(Preset::paper);
    World world(params, grower(params.grn));
    std::map<int, World> sizes;
    for (int size : {250, 500, 1000}) {
      while (world.cell_count() < static_cast<std::size_t>(size)) world.step();
      sizes.emplace(size, world);
    }
    return sizes;
  }();
  return worlds.at(cells);
}

// Steps timed per copy of the grown world: few enough that the organism stays near its size
// (a cell doubles in about 430 steps), many enough to hide the paused copy.
constexpr int kStepsPerCopy = 10;

void BM_WorldStep(benchmark::State& state) {
  const World& grown = grown_world(static_cast<int>(state.range(0)));
  double cell_steps = 0, contacts = 0;
  for (auto _ : state) {
    state.PauseTiming();
    World world = grown;
    // A copy's vectors have no spare capacity, unlike those of a running world: the first step's
    // reallocations (and page faults) belong to the copy, so they stay out of the timing.
    world.step();
    state.ResumeTiming();
    for (int s = 0; s < kStepsPerCopy; ++s) {
      cell_steps += static_cast<double>(world.cell_count());
      contacts += static_cast<double>(world.contacts().size());
      world.step();
    }
  }
  state.counters["ns_per_cell_step"] = benchmark::Counter(
      cell_steps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cell_steps_per_s"] = benchmark::Counter(cell_steps, benchmark::Counter::kIsRate);
  state.counters["cells"] = cell_steps / (static_cast<double>(state.iterations()) * kStepsPerCopy);
  state.counters["contacts_per_cell"] = contacts / cell_steps;
}
BENCHMARK(BM_WorldStep)->Arg(250)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace benthic
