// Benchmark of the GRN step of an organism (SPEC.md §6): GrnNetwork::step_cells on 1000 cells for
// genomes of 0, 10 and 50 regulatory proteins, in ns per cell-step, against the same step done
// one cell at a time with step_cell (the ratio is what the batched product buys).
#include <benchmark/benchmark.h>

#include "engine/core/random.hpp"
#include "engine/core/world_params.hpp"
#include "engine/grn/network.hpp"
#include "engine/grn/random_genome.hpp"

namespace benthic {
namespace {

constexpr int kCells = 1000;

struct Organism {
  GrnNetwork network;
  Eigen::MatrixXd concentrations;
};

// A random paper genome with `regulatory` regulatory proteins, its cells' inputs drawn in [0, 1]
// (the inputs are not targets: they stay as drawn, as if every cell sensed a steady world).
Organism organism(int regulatory) {
  const GrnParams grn = world_params(Preset::paper).grn;
  RandomStream random(static_cast<std::uint64_t>(regulatory), Purpose::test);
  RandomGenomeShape shape;
  shape.regulatory = regulatory;
  Organism o{GrnNetwork(random_genome(grn, shape, random), grn), {}};
  o.concentrations = o.network.initial_concentrations(kCells);
  for (int c = 0; c < kCells; ++c)
    for (int i = 0; i < o.network.input_count(); ++i) o.concentrations(i, c) = random.uniform();
  return o;
}

void report(benchmark::State& state, const GrnNetwork& network) {
  const double cell_steps = static_cast<double>(state.iterations()) * kCells;
  state.counters["ns_per_cell_step"] = benchmark::Counter(
      cell_steps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cell_steps_per_s"] = benchmark::Counter(cell_steps, benchmark::Counter::kIsRate);
  // 2 T K multiply-adds per cell: the product's size.
  state.counters["madds_per_cell"] = 2.0 * network.target_count() * network.regulator_count();
}

void BM_GrnStepCells(benchmark::State& state) {
  Organism o = organism(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    o.network.step_cells(o.concentrations);
    benchmark::DoNotOptimize(o.concentrations.data());
  }
  report(state, o.network);
}
BENCHMARK(BM_GrnStepCells)->Arg(0)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

void BM_GrnStepOneCellAtATime(benchmark::State& state) {
  Organism o = organism(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (int c = 0; c < kCells; ++c) o.network.step_cell(o.concentrations.col(c));
    benchmark::DoNotOptimize(o.concentrations.data());
  }
  report(state, o.network);
}
BENCHMARK(BM_GrnStepOneCellAtATime)->Arg(0)->Arg(10)->Arg(50)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace benthic
