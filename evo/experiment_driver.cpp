#include "evo/experiment_driver.hpp"

namespace benthic {

void ExperimentDriver::submit(Run& run) {
  for (EvaluationTask& task : run.pending_tasks()) evaluator_.submit(std::move(task));
}

bool ExperimentDriver::run(const std::function<bool()>& stop_requested) {
  // A run whose population needs no simulation at all (everything reused) completes at once.
  auto settle = [&](Run& run) {
    while (!run.finished() && run.complete()) {
      const GenerationStats stats = run.score();
      observer_.generation_scored(run, stats);
      run.advance();
      observer_.run_advanced(run);
      if (!run.finished()) submit(run);
    }
  };
  for (Run& run : runs_)
    if (!run.finished()) submit(run);
  for (Run& run : runs_) settle(run);
  while (evaluator_.in_flight() > 0) {
    if (stop_requested()) return false;
    const auto outcome = evaluator_.next_result();
    if (!outcome) break;
    Run& run = runs_.at(outcome->run);
    run.record(outcome->genome_id, outcome->evaluation);
    settle(run);
  }
  for (const Run& run : runs_)
    if (!run.finished()) return false;
  return true;
}

}  // namespace benthic
