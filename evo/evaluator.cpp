#include "evo/evaluator.hpp"

#include <algorithm>
#include <exception>
#include <numeric>
#include <string>
#include <vector>

#include "engine/world/simulate.hpp"

namespace benthic {

namespace {

Evaluation evaluate_one_draw(const WorldParams& world, const Genome& genome, Descriptor descriptor,
                             const EvaluationBudget& budget) {
  Evaluation e;
  try {
    const SimulationResult r = simulate(world, genome, nullptr, budget);
    e.seconds = r.wall_seconds;
    e.descriptor = shape_of(descriptor).values(r.descriptors);
    if (r.failed) {
      e.failed = true;
      e.failure_reason = r.failure;
      e.survival = 0.0;
    } else {
      e.survival = r.survival;
    }
  } catch (const std::exception& ex) {
    // A genome that cannot even be simulated (e.g. it does not fit the world's GRN).
    e = failed_evaluation(std::string("evaluation threw: ") + ex.what(),
                          shape_of(descriptor).dimension(world.descriptors));
  }
  return e;
}

}  // namespace

Evaluation evaluate_genome(const WorldParams& world, const Genome& genome, Descriptor descriptor,
                           const EvaluationBudget& budget) {
  const int draws = world.simulation.noise_draws;
  if (draws <= 1) return evaluate_one_draw(world, genome, descriptor, budget);
  // The median over noise draws (world.noise_draws): any failed draw fails the evaluation.
  std::vector<Evaluation> results;
  double seconds = 0;
  for (int k = 0; k < draws; ++k) {
    WorldParams draw = world;
    draw.simulation.noise_seed = world.simulation.noise_seed + k;
    results.push_back(evaluate_one_draw(draw, genome, descriptor, budget));
    seconds += results.back().seconds;
    if (results.back().failed) {
      Evaluation failed = std::move(results.back());
      failed.failure_reason =
          "noise draw " + std::to_string(draw.simulation.noise_seed) + ": " + failed.failure_reason;
      failed.seconds = seconds;
      return failed;
    }
  }
  std::vector<std::size_t> order(results.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return results[a].survival < results[b].survival;
  });
  const std::size_t lower = order[(results.size() - 1) / 2], upper = order[results.size() / 2];
  Evaluation median = results[lower];  // its descriptors
  median.survival = 0.5 * (results[lower].survival + results[upper].survival);
  median.seconds = seconds;
  return median;
}

std::optional<EvaluationOutcome> SerialEvaluator::next_result() {
  if (queue_.empty()) return std::nullopt;
  EvaluationTask task = std::move(queue_.front());
  queue_.pop_front();
  return EvaluationOutcome{task.run, task.genome_id,
                           evaluate_genome(world_, task.genome, task.descriptor, budget_)};
}

}  // namespace benthic
