// Benchmark of the master's novelty scoring (SPEC.md §7): a population of 200 Nm2-like
// descriptors (2,000 values) against archives of 2,000, 10,000 and 30,000 entries (a paper run's
// archive grows by about 100 a generation). k = 15 is the job default; k = 10^9 can never fill its
// nearest set, so no distance stops early: the cost of computing every distance in full, with the
// same code. Counter `ns_per_value`: time per individual x candidate x descriptor value, the unit
// of the farm model's novelty cost (jobs/plan/farm_model.cpp).
//
// Real descriptors: BENTHIC_NOVELTY_SAMPLE=FILE:P adds BM_NoveltyScoresOfSample, FILE holding
// rows of 2,000 float64 (an Nm2 run's archive, then its last population), the last P rows scored
// against the others. docs/benchmarks.md says how such a file is written with h5py.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <span>
#include <string>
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

void BM_NoveltyScoresOfSample(benchmark::State& state, const std::string& file,
                              std::size_t population_size) {
  std::ifstream in(file, std::ios::binary);
  std::vector<std::vector<double>> rows;
  for (std::vector<double> row(2000); in.read(reinterpret_cast<char*>(row.data()), 2000 * 8);)
    rows.push_back(row);
  if (rows.size() <= population_size) {
    state.SkipWithError(("BENTHIC_NOVELTY_SAMPLE: " + file + " has too few rows").c_str());
    return;
  }
  NoveltyArchive archive;
  for (std::size_t i = 0; i + population_size < rows.size(); ++i)
    archive.add(rows[i], GenomeId{1}, 0);
  const std::vector<std::span<const double>> views(rows.end() - population_size, rows.end());
  const int k = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(novelty_scores(archive, views, k, false));
  const double values = static_cast<double>(population_size) * rows.size() * 2000.0;
  state.counters["ns_per_value"] = benchmark::Counter(
      values * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Registered before Google Benchmark's main reads its flags.
const bool sample_registered = [] {
  const char* sample = std::getenv("BENTHIC_NOVELTY_SAMPLE");
  if (!sample) return false;
  const std::string text(sample);
  const std::size_t colon = text.rfind(':');
  const std::string file = text.substr(0, colon);
  const std::size_t population =
      colon == std::string::npos ? 60 : std::stoul(text.substr(colon + 1));
  benchmark::RegisterBenchmark("BM_NoveltyScoresOfSample", BM_NoveltyScoresOfSample, file,
                               population)
      ->Arg(15)
      ->Arg(1000000000)
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace benthic
