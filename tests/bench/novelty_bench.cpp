// Benchmark of the master's novelty scoring (SPEC.md §7): a population of 200 Nm2-like
// descriptors (2,000 values) against archives of 2,000, 10,000 and 30,000 entries (a paper run's
// archive grows by about 100 a generation). k = 15 is the job default; k = 10^9 can never fill its
// nearest set, so no distance stops early: the cost of computing every distance in full, with the
// same code. Counter `ns_per_value`: time per individual x candidate x descriptor value, the unit
// of the farm model's novelty cost (jobs/farm_model.cpp).
#include <benchmark/benchmark.h>

#include <span>
#include <vector>

#include "evo/novelty.hpp"
#include "tests/evo/descriptor_samples.hpp"

namespace benthic {
namespace {

constexpr std::size_t kPopulation = 200;

void BM_NoveltyScores(benchmark::State& state) {
  const auto archived = static_cast<std::size_t>(state.range(0));
  const int k = static_cast<int>(state.range(1));
  NoveltyArchive archive;
  for (const auto& d : image_descriptors(archived, 1)) archive.add(d, GenomeId{1}, 0);
  const std::vector<std::vector<double>> population = image_descriptors(kPopulation, 2);
  const std::vector<std::span<const double>> views(population.begin(), population.end());
  for (auto _ : state) benchmark::DoNotOptimize(novelty_scores(archive, views, k, false));
  const double values = static_cast<double>(kPopulation) * (archived + kPopulation) * 2000.0;
  state.counters["ns_per_value"] = benchmark::Counter(
      values * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_NoveltyScores)
    ->ArgsProduct({{2000, 10000, 30000}, {15, 1000000000}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace benthic
