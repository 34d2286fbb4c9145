// One evaluation end to end (SPEC.md §1, §7, §8): stop conditions, budgets, the descriptors'
// survival and cell count, and determinism of results and trajectories.
#include "engine/world/simulate.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "engine/core/random.hpp"
#include "engine/grn/random_genome.hpp"
#include "engine/world/nutrient_sources.hpp"
#include "genomes.hpp"

namespace benthic {
namespace {

// Random paper genomes from one fixed stream. Drawing the first 200 and simulating them at the
// paper's defaults found these that divide on to tens or hundreds of cells (most of the others
// stop at 8 cells or fewer): draws 31, 34 and 166 grow past 1000 cells by t = 35, draw 95 reaches
// 92 cells and dies at t = 48.4. tests/data/genomes/grower_thousand.json is draw 31,
// grower_hundred.json draw 95.
constexpr int kGrowerDraws[] = {31, 34, 95, 166};

Genome drawn_genome(int draw, const GrnParams& grn) {
  RandomStream stream(1, Purpose::test);
  Genome genome;
  for (int i = 0; i <= draw; ++i) genome = random_genome(grn, RandomGenomeShape{}, stream);
  return genome;
}

// The paper's world, the growers stopped at 150 cells so that a run takes well under a second.
WorldParams capped_world() {
  WorldParams params = world_params(Preset::paper);
  params.simulation.max_cells = 150;
  return params;
}

// A digest of a whole trajectory: every frame's step, clock and cells (ids, parents, positions,
// radii, energies, states), by bit pattern.
class HashingRecorder final : public Recorder {
 public:
  explicit HashingRecorder(int interval) : interval_(interval) {}
  int interval() const override { return interval_; }
  void record(const Frame& f) override {
    ++frames_;
    add(static_cast<std::uint64_t>(f.step));
    add_bits(f.clock);
    add(f.id.size());
    for (std::size_t i = 0; i < f.id.size(); ++i) {
      add(index_of(f.id[i]));
      add(index_of(f.parent[i]));
      for (int k = 0; k < 3; ++k) add_bits(f.position[i][k]);
      add_bits(f.radius[i]);
      add_bits(f.light[i]);
      add_bits(f.nutrient[i]);
      add(static_cast<std::uint64_t>(f.state[i]));
    }
  }
  std::uint64_t hash() const { return hash_; }
  int frames() const { return frames_; }

 private:
  void add(std::uint64_t v) { hash_ = hash_combine(hash_, v); }
  void add_bits(double v) { add(std::bit_cast<std::uint64_t>(v)); }

  int interval_;
  int frames_ = 0;
  std::uint64_t hash_ = 0;
};

// Everything but the wall time, bit for bit.
void expect_same_result(const SimulationResult& a, const SimulationResult& b) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.survival), std::bit_cast<std::uint64_t>(b.survival));
  EXPECT_EQ(a.stop, b.stop);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.max_cells, b.max_cells);
  EXPECT_EQ(a.failed, b.failed);
  EXPECT_TRUE(a.descriptors == b.descriptors);
}

TEST(Simulate, SameGenomeAndSeedGiveBitIdenticalResultsAndTrajectories) {
  const WorldParams params = capped_world();
  for (int draw : kGrowerDraws) {
    SCOPED_TRACE("draw " + std::to_string(draw));
    const Genome genome = drawn_genome(draw, params.grn);
    HashingRecorder first(1), second(1);
    const SimulationResult a = simulate(params, genome, &first);
    const SimulationResult b = simulate(params, genome, &second);
    EXPECT_GE(a.max_cells, 20);  // the property is shown on organisms, not on single cells
    expect_same_result(a, b);
    EXPECT_EQ(first.frames(), a.steps + 1);
    EXPECT_EQ(first.hash(), second.hash());
  }
}

TEST(Simulate, ARecorderChangesNothingInTheResult) {
  const WorldParams params = capped_world();
  for (int draw : {kGrowerDraws[0], kGrowerDraws[3]}) {
    const Genome genome = drawn_genome(draw, params.grn);
    HashingRecorder recorder(7);
    const SimulationResult watched = simulate(params, genome, &recorder);
    expect_same_result(watched, simulate(params, genome));
    // The initial state, every 7th step, and the final state when it falls between.
    EXPECT_EQ(recorder.frames(), 1 + watched.steps / 7 + (watched.steps % 7 != 0));
  }
}

TEST(Simulate, QuiescentSeedSurvivesUntilItsLightRunsOutInBothPresets) {
  // SPEC 1: step 6251, survival 41.6733, or one step later (41.680) by rounding.
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    SCOPED_TRACE(enum_name(preset));
    const WorldParams params = world_params(preset);
    const SimulationResult r = simulate(params, test::genome_favouring({Output::q}, params.grn));
    EXPECT_EQ(r.stop, StopReason::extinct);
    EXPECT_FALSE(r.failed);
    EXPECT_EQ(r.max_cells, 1);
    EXPECT_TRUE(r.steps == 6251 || r.steps == 6252) << r.steps;
    const double survival = r.steps == 6251 ? 41.6733 : 41.680;
    EXPECT_NEAR(r.survival, survival, 1e-4);
  }
}

TEST(Simulate, ApoptosisAtOnceSurvivesOneStep) {
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    const WorldParams params = world_params(preset);
    const SimulationResult r = simulate(params, test::genome_favouring({Output::a}, params.grn));
    EXPECT_EQ(r.stop, StopReason::extinct);
    EXPECT_EQ(r.steps, 1);
    EXPECT_EQ(r.survival, params.simulation.dt);
    EXPECT_EQ(r.max_cells, 1);
  }
}

TEST(Simulate, TooManyCellsStopsAtTheFirstStepOverTheLimit) {
  WorldParams params = world_params(Preset::paper);
  params.simulation.max_cells = 40;
  const Genome grower = drawn_genome(kGrowerDraws[0], params.grn);
  const SimulationResult r = simulate(params, grower);
  EXPECT_EQ(r.stop, StopReason::too_many_cells);
  EXPECT_FALSE(r.failed);  // a legitimate end: the organism is as big as the world allows
  EXPECT_GT(r.max_cells, params.simulation.max_cells);
  EXPECT_NEAR(r.survival, r.steps * params.simulation.dt, 1e-9);
  // One step less, and the organism was still within the limit.
  const SimulationResult before = simulate(params, grower, nullptr, EvaluationBudget{r.steps - 1});
  EXPECT_EQ(before.stop, StopReason::step_budget);
  EXPECT_LE(before.max_cells, params.simulation.max_cells);
}

TEST(Simulate, StepBudgetMakesAFailedResult) {
  const WorldParams params = world_params(Preset::paper);
  const SimulationResult r = simulate(params, test::genome_favouring({Output::q}, params.grn),
                                      nullptr, EvaluationBudget{500, 0.0});
  EXPECT_EQ(r.stop, StopReason::step_budget);
  EXPECT_TRUE(r.failed);
  EXPECT_NE(r.failure.find("500"), std::string::npos) << r.failure;
  EXPECT_EQ(r.steps, 500);
  EXPECT_NEAR(r.survival, 500 * params.simulation.dt, 1e-12);  // kept for diagnosis
}

TEST(Simulate, WallBudgetMakesAFailedResult) {
  // The clock is read every 64 steps: a budget no step can meet stops at step 64.
  const WorldParams params = world_params(Preset::paper);
  const SimulationResult r = simulate(params, test::genome_favouring({Output::q}, params.grn),
                                      nullptr, EvaluationBudget{0, 1e-12});
  EXPECT_EQ(r.stop, StopReason::wall_budget);
  EXPECT_TRUE(r.failed);
  EXPECT_EQ(r.steps, 64);
  EXPECT_FALSE(r.failure.empty());
}

TEST(Simulate, Nm0HoldsTheSurvivalAndTheLargestCellCount) {
  const WorldParams params = capped_world();
  for (const Genome& genome : {test::genome_favouring({Output::q}, params.grn),
                               drawn_genome(kGrowerDraws[3], params.grn)}) {
    const SimulationResult r = simulate(params, genome);
    EXPECT_EQ(r.descriptors.nm0[0], r.survival);
    EXPECT_EQ(r.descriptors.nm0[1], r.max_cells);
  }
}

TEST(Simulate, WorldSeedChangesTheLayoutAndTheResultOfAGrower) {
  const WorldParams params = capped_world();
  WorldParams reseeded = params;
  reseeded.simulation.seed = 7;
  const auto sources = generate_nutrient_sources(params);
  const auto moved = generate_nutrient_sources(reseeded);
  ASSERT_EQ(sources.size(), moved.size());
  // Source 0 sits at the seed whatever the seed; the others are drawn.
  EXPECT_EQ(sources[0].position, moved[0].position);
  int same = 0;
  for (std::size_t i = 1; i < sources.size(); ++i) same += sources[i].position == moved[i].position;
  EXPECT_EQ(same, 0);

  const Genome grower = drawn_genome(kGrowerDraws[2], params.grn);
  const SimulationResult a = simulate(params, grower);
  const SimulationResult b = simulate(reseeded, grower);
  EXPECT_FALSE(a.survival == b.survival && a.max_cells == b.max_cells &&
               a.descriptors == b.descriptors);
}

}  // namespace
}  // namespace benthic
