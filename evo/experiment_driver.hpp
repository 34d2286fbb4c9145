// The GA loop of an experiment: the driver advances every run with whatever Evaluator it is
// given. Runs advance independently: as soon as one run's generation is complete it is scored,
// told to the observer (stored), bred, and its next tasks are submitted, while the other runs'
// evaluations are still in flight. It needs only Run and the Evaluator seam, so it knows
// nothing of files, MPI or the command line.
#pragma once

#include <functional>
#include <vector>

#include "evo/evaluator.hpp"
#include "evo/run.hpp"

namespace benthic {

// What the driver tells the outside world (console progress, the store, checkpoints).
class ExperimentObserver {
 public:
  virtual ~ExperimentObserver() = default;
  // A generation was scored: `run.state().population` holds it with its results and novelty.
  virtual void generation_scored(const Run& run, const GenerationStats& stats) = 0;
  // The run advanced (bred its next population, or finished): its state is checkpointable.
  virtual void run_advanced(const Run& run) = 0;
};

class ExperimentDriver {
 public:
  ExperimentDriver(std::vector<Run> runs, Evaluator& evaluator, ExperimentObserver& observer)
      : runs_(std::move(runs)), evaluator_(evaluator), observer_(observer) {}

  // Advances every run until all are finished, or until `stop_requested()` returns true (checked
  // between results); returns true when all runs finished. After a stop, each run's state is its
  // last advanced state (in-flight results are discarded: they are recomputed on resume).
  bool run(const std::function<bool()>& stop_requested = [] { return false; });

  const std::vector<Run>& runs() const { return runs_; }

 private:
  void submit(Run& run);

  std::vector<Run> runs_;
  Evaluator& evaluator_;
  ExperimentObserver& observer_;
};

}  // namespace benthic
