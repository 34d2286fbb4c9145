// One run's generation loop with the serial evaluator: determinism, independence from the order
// results arrive in, and selection that works.
#include "evo/run.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "engine/core/random.hpp"
#include "evo/evaluator.hpp"
#include "evo/generation_stats.hpp"

namespace benthic {
namespace {

WorldParams small_world() {
  WorldParams w = world_params(Preset::paper);
  w.simulation.duration = 60;
  w.simulation.max_cells = 60;
  return w;
}

EvoParams small_evo(int population, int generations) {
  EvoParams e = evo_params(Preset::paper);
  e.evolution.population = population;
  e.evolution.generations = generations;
  e.novelty.k = 5;
  return e;
}

// Runs a run to its end with any evaluator; returns its per-generation statistics.
std::vector<GenerationStats> run_to_end(Run& run, Evaluator& evaluator) {
  std::vector<GenerationStats> stats;
  while (!run.finished()) {
    for (auto& t : run.pending_tasks()) evaluator.submit(std::move(t));
    while (auto outcome = evaluator.next_result()) {
      EXPECT_TRUE(run.record(outcome->genome_id, outcome->evaluation));
    }
    stats.push_back(run.score());
    run.advance();
  }
  return stats;
}

// Returns each batch's results in a shuffled order, to prove that arrival order does not matter.
class ShufflingEvaluator final : public Evaluator {
 public:
  explicit ShufflingEvaluator(const WorldParams& w) : inner_(w, {}) {}
  void submit(EvaluationTask task) override { inner_.submit(std::move(task)); }
  std::optional<EvaluationOutcome> next_result() override {
    if (ready_.empty()) {
      while (auto r = inner_.next_result()) ready_.push_back(std::move(*r));
      for (std::size_t i = ready_.size(); i > 1; --i)
        std::swap(ready_[i - 1], ready_[rng_.below(i)]);
    }
    if (ready_.empty()) return std::nullopt;
    EvaluationOutcome r = std::move(ready_.back());
    ready_.pop_back();
    return r;
  }
  std::size_t in_flight() const override { return inner_.in_flight() + ready_.size(); }

 private:
  SerialEvaluator inner_;
  std::vector<EvaluationOutcome> ready_;
  RandomStream rng_{77, Purpose::test};
};

void clear_timings(std::vector<Individual>& population) {
  for (auto& ind : population) ind.evaluation.seconds = 0;
}

TEST(Run, SmallRunIsIdenticalEveryTimeAndWhateverTheArrivalOrder) {
  const WorldParams world = small_world();
  const EvoParams evo = small_evo(12, 4);
  benthic::Run a({0, "nm0", 3}, evo, world);
  benthic::Run b({0, "nm0", 3}, evo, world);
  benthic::Run c({0, "nm0", 3}, evo, world);
  SerialEvaluator serial_a(world, {}), serial_b(world, {});
  ShufflingEvaluator shuffled(world);
  auto sa = run_to_end(a, serial_a);
  auto sb = run_to_end(b, serial_b);
  auto sc = run_to_end(c, shuffled);
  auto pa = a.state().population, pb = b.state().population, pc = c.state().population;
  clear_timings(pa), clear_timings(pb), clear_timings(pc);
  EXPECT_EQ(pa, pb);
  EXPECT_EQ(pa, pc);
  ASSERT_EQ(sa.size(), 4u);
  for (std::size_t g = 0; g < sa.size(); ++g) {
    EXPECT_EQ(sa[g].best, sc[g].best);
    EXPECT_EQ(sa[g].median, sc[g].median);
    EXPECT_EQ(sa[g].archive_size, sc[g].archive_size);
  }
  EXPECT_EQ(a.state().archive.size(), c.state().archive.size());
  EXPECT_GT(a.state().archive.size(), 0u);
}

TEST(Run, ReusedResultsEqualAFreshEvaluation) {
  const WorldParams world = small_world();
  benthic::Run run({0, "survival", 5}, small_evo(12, 3), world);
  SerialEvaluator serial(world, {});
  run_to_end(run, serial);
  int reused = 0;
  for (const Individual& ind : run.state().population) {
    if (ind.needs_evaluation) continue;
    ++reused;
    const Evaluation fresh = evaluate_genome(world, ind.genome, Descriptor::nm0, {});
    EXPECT_EQ(fresh.survival, ind.evaluation.survival);
    EXPECT_EQ(fresh.descriptor, ind.evaluation.descriptor);
  }
  EXPECT_GT(reused, 0);  // at least the elite
}

TEST(EvaluateGenome, SeveralNoiseDrawsGiveTheMedianDraw) {
  // world.noise_draws = K: the median survival over noise seeds s .. s + K - 1, the descriptors
  // of the median draw.
  WorldParams world = small_world();
  world.simulation.noise_seed = 3;
  // A genome whose outcome depends on the draw (one that divides).
  const benthic::Run run({0, "survival", 5}, small_evo(40, 1), world);
  Genome genome;
  std::vector<Evaluation> single;
  for (const Individual& candidate : run.state().population) {
    single.clear();
    for (int k = 0; k < 3; ++k) {
      WorldParams one = world;
      one.simulation.noise_seed = 3 + k;
      single.push_back(evaluate_genome(one, candidate.genome, Descriptor::nm0, {}));
    }
    genome = candidate.genome;
    if (single[0].survival != single[1].survival && single[1].survival != single[2].survival &&
        single[0].survival != single[2].survival)
      break;
  }
  ASSERT_NE(single[0].survival, single[1].survival) << "no genome with three distinct draws";
  world.simulation.noise_draws = 3;
  const Evaluation median = evaluate_genome(world, genome, Descriptor::nm0, {});
  std::vector<double> survival{single[0].survival, single[1].survival, single[2].survival};
  std::sort(survival.begin(), survival.end());
  EXPECT_EQ(median.survival, survival[1]);
  bool descriptor_of_a_median_draw = false;
  for (const Evaluation& e : single)
    descriptor_of_a_median_draw |= e.survival == survival[1] && e.descriptor == median.descriptor;
  EXPECT_TRUE(descriptor_of_a_median_draw);
  world.simulation.noise_draws = 2;
  const Evaluation two = evaluate_genome(world, genome, Descriptor::nm0, {});
  EXPECT_EQ(two.survival, 0.5 * (single[0].survival + single[1].survival));
}

TEST(Run, DifferentSeedsGiveDifferentRuns) {
  const WorldParams world = small_world();
  benthic::Run a({0, "survival", 1}, small_evo(10, 1), world);
  benthic::Run b({0, "survival", 2}, small_evo(10, 1), world);
  EXPECT_NE(a.state().population[0].genome, b.state().population[0].genome);
}

TEST(GenerationStats, QuartilesInterpolateLikeNumpy) {
  const std::vector<double> v{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
}

}  // namespace
}  // namespace benthic
