// Benchmarks of whole evaluations (simulate(), as a worker runs them): evaluations per second on
// the 200 random genomes of a paper run's generation 0, and on genomes that grow to hundreds of
// cells, with their cell-steps per second.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "engine/grn/random_genome.hpp"
#include "engine/world/simulate.hpp"
#include "evo/breeding.hpp"
#include "io/genome/genome_file.hpp"
#include "io/job/job_params.hpp"

namespace benthic {
namespace {

// Counts the cells of every step (interval 1; the initial state, step 0, is left out).
class CellStepCounter final : public Recorder {
 public:
  int interval() const override { return 1; }
  void record(const Frame& frame) override {
    if (frame.step > 0) cell_steps += static_cast<double>(frame.position.size());
  }
  double cell_steps = 0;
};

struct Totals {
  double cell_steps = 0;
  double steps = 0;
  double evaluations = 0;
};

SimulationResult evaluate(const WorldParams& params, const Genome& genome, Totals& totals) {
  CellStepCounter counter;
  const SimulationResult r = simulate(params, genome, &counter);
  totals.cell_steps += counter.cell_steps;
  totals.steps += r.steps;
  totals.evaluations += 1;
  return r;
}

void report(benchmark::State& state, const Totals& t) {
  using benchmark::Counter;
  state.counters["evaluations_per_s"] = Counter(t.evaluations, Counter::kIsRate);
  state.counters["cell_steps_per_s"] = Counter(t.cell_steps, Counter::kIsRate);
  state.counters["ns_per_cell_step"] =
      Counter(t.cell_steps * 1e-9, Counter::kIsRate | Counter::kInvert);
  state.counters["steps_per_evaluation"] = t.steps / t.evaluations;
  state.counters["cells_per_step"] = t.cell_steps / t.steps;
}

// Generation 0 of a paper run with run seed 1: RandomStream(1, initial_population, i), i < 200.
void BM_EvaluateGeneration0(benchmark::State& state) {
  const JobParams job = job_params(Preset::paper);
  const NextPopulation population =
      initial_population(job.world.input_count(), job.evo.evolution, 1, GenomeId{1});
  Totals totals;
  double big_seconds = 0, seconds = 0;  // where the time goes: organisms of > 500 cells
  int big = 0;
  for (auto _ : state)
    for (const Individual& individual : population.individuals) {
      const SimulationResult r = evaluate(job.world, individual.genome, totals);
      seconds += r.wall_seconds;
      if (r.max_cells > 500) big_seconds += r.wall_seconds, ++big;
    }
  report(state, totals);
  state.counters["genomes"] = static_cast<double>(population.individuals.size());
  state.counters["genomes_over_500_cells"] = big / static_cast<double>(state.iterations());
  state.counters["time_share_over_500_cells"] = big_seconds / seconds;
}
BENCHMARK(BM_EvaluateGeneration0)->Iterations(1)->Unit(benchmark::kSecond);

// The sample growers of tests/data/genomes (located from this file: benchmarks have no
// source-dir definition): grower_hundred reaches 92 cells and dies at t = 48.4, grower_thousand
// passes max_cells (1000) at t = 34.5.
constexpr const char* kGrowers[] = {"grower_hundred.json", "grower_thousand.json"};

void BM_EvaluateGrower(benchmark::State& state) {
  const WorldParams params = world_params(Preset::paper);
  const std::string name = kGrowers[state.range(0)];
  const auto path =
      std::filesystem::path(__FILE__).parent_path() / ".." / "data" / "genomes" / name;
  const Genome genome = load_genome(path, params.grn).genome;
  Totals totals;
  int max_cells = 0;
  for (auto _ : state) max_cells = evaluate(params, genome, totals).max_cells;
  state.SetLabel(name);
  report(state, totals);
  state.counters["max_cells"] = max_cells;
}
BENCHMARK(BM_EvaluateGrower)->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond);

// A quiescent seed: one cell that never divides and draws no random number, 6,251 steps until its
// light runs out; almost all of its cost is the world's fixed cost per step. /0: the 2016
// program's quiescent.dna (tests/data/reference-2016) in original-2016 (in the paper preset that
// genome divides); /1: the paper preset's first quiescent random draw (draw 5 of
// RandomStream(1, test)), as tests/bench/instructions_quiescent_seed.cpp. No recorder (its frame
// copies would be most of the time of a one-cell step): the cell-steps are the steps.
void BM_EvaluateQuiescentSeed(benchmark::State& state) {
  const bool paper = state.range(0) == 1;
  const WorldParams params = world_params(paper ? Preset::paper : Preset::original_2016);
  Genome genome;
  if (paper) {
    RandomStream stream(1, Purpose::test);
    for (int draw = 0; draw <= 5; ++draw)
      genome = random_genome(params.grn, RandomGenomeShape{}, stream);
  } else {
    const auto path = std::filesystem::path(__FILE__).parent_path() / ".." / "data" /
                      "reference-2016" / "quiescent.dna";
    genome = load_genome(path, params.grn).genome;
  }
  double steps = 0, evaluations = 0;
  int max_cells = 0;
  for (auto _ : state) {
    const SimulationResult r = simulate(params, genome);
    steps += r.steps, evaluations += 1, max_cells = r.max_cells;
  }
  using benchmark::Counter;
  state.SetLabel(paper ? "paper, draw 5" : "original-2016, quiescent.dna");
  state.counters["evaluations_per_s"] = Counter(evaluations, Counter::kIsRate);
  state.counters["ns_per_step"] = Counter(steps * 1e-9, Counter::kIsRate | Counter::kInvert);
  state.counters["steps_per_evaluation"] = steps / evaluations;
  state.counters["max_cells"] = max_cells;
}
BENCHMARK(BM_EvaluateQuiescentSeed)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace benthic
