// Selection works: in a short run (population 50, 10 generations) the median survival rises
// from generation 0's (most random genomes die early) to at least the quiescent seed's 41.7.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "evo/evaluator.hpp"
#include "evo/run.hpp"

namespace benthic {
namespace {

TEST(SelectionWorks, MedianSurvivalRisesToTheQuiescentSeedsWithinTenGenerations) {
  WorldParams world = world_params(Preset::paper);
  world.simulation.duration = 60;  // long enough to tell a quiescent seed (41.7) from early deaths
  world.simulation.max_cells = 100;  // bounds the cost of the few explosive growers
  EvoParams evo = evo_params(Preset::paper);
  evo.evolution.population = 50;
  evo.evolution.generations = 10;
  for (const char* condition : {"survival", "nm0"}) {
    benthic::Run run({0, condition, 11}, evo, world);
    SerialEvaluator evaluator(world, {});
    std::vector<GenerationStats> stats;
    while (!run.finished()) {
      for (auto& t : run.pending_tasks()) evaluator.submit(std::move(t));
      while (auto r = evaluator.next_result()) run.record(r->genome_id, r->evaluation);
      stats.push_back(run.score());
      std::printf("%s gen %d median %.3f best %.3f\n", condition, stats.back().generation,
                  stats.back().median, stats.back().best);
      run.advance();
    }
    EXPECT_LT(stats.front().median, 41.0) << condition;
    EXPECT_GT(stats.back().median, stats.front().median) << condition;
    if (std::string(condition) == "survival") {
      // Half the selection of a novelty run rewards being different, so only the survival-only
      // condition is expected to crowd at the first optimum this quickly.
      EXPECT_GE(stats.back().median, 41.6);
    } else {
      EXPECT_GE(stats.back().best, 41.6);
      EXPECT_GT(stats.back().archive_size, 0u);
    }
  }
}

}  // namespace
}  // namespace benthic
