#include "engine/world/simulate.hpp"

#include <algorithm>
#include <chrono>

#include "engine/mechanics/numerical_error.hpp"
#include "engine/world/world.hpp"

namespace benthic {
SimulationResult simulate(const WorldParams& params, const Genome& genome, Recorder* recorder,
                          const EvaluationBudget& budget) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  SimulationResult result;
  World world(params, genome);
  DescriptorRecorder descriptors(params.descriptors, world.cell_count());
  const int interval = recorder ? std::max(1, recorder->interval()) : 0;
  if (recorder) recorder->record(world.frame());
  std::size_t max_cells = world.cell_count();
  const std::size_t cell_limit = static_cast<std::size_t>(params.simulation.max_cells);
  try {
    for (;;) {
      if (budget.stop && budget.stop->load(std::memory_order_relaxed))
        throw SimulationInterrupted{};
      world.step();
      const std::size_t n = world.cell_count();
      max_cells = std::max(max_cells, n);
      descriptors.observe(world.clock(), world.cells().position, world.cells().radius, n);
      if (recorder && world.steps() % interval == 0) recorder->record(world.frame());
      if (n == 0) {
        result.stop = StopReason::extinct;
        break;
      }
      if (n > cell_limit) {
        result.stop = StopReason::too_many_cells;
        break;
      }
      if (world.clock() > params.simulation.duration) {
        result.stop = StopReason::duration;
        break;
      }
      if (budget.max_steps > 0 && world.steps() >= budget.max_steps) {
        result.stop = StopReason::step_budget;
        result.failed = true;
        result.failure = "step budget of " + std::to_string(budget.max_steps) + " steps exceeded";
        break;
      }
      // The wall clock is read every 64 steps: cheap, and a budget is seconds anyway.
      if (budget.wall_seconds > 0 && world.steps() % 64 == 0 &&
          std::chrono::duration<double>(Clock::now() - start).count() > budget.wall_seconds) {
        result.stop = StopReason::wall_budget;
        result.failed = true;
        result.failure = "wall-clock budget of " + std::to_string(budget.wall_seconds) +
                         " s exceeded at step " + std::to_string(world.steps());
        break;
      }
    }
  } catch (const NumericalError& e) {
    result.stop = StopReason::numerical;
    result.failed = true;
    result.failure =
        std::string("numerical error at step ") + std::to_string(world.steps()) + ": " + e.what();
  }
  if (recorder && world.steps() % interval != 0) recorder->record(world.frame());
  result.survival = world.clock();
  result.steps = world.steps();
  result.max_cells = static_cast<int>(max_cells);
  result.descriptors = descriptors.finish(result.survival);
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return result;
}

}  // namespace benthic
