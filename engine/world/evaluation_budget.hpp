// The budget of one evaluation, the job file's [guards]: an evaluation over it is a failed
// evaluation. Also the one way to stop an evaluation from outside (a stop signal).
#pragma once

#include <atomic>

#include "engine/core/param_info.hpp"

namespace benthic {

struct EvaluationBudget {
  int max_steps = 0;  // 0: the steps implied by world.duration / world.dt
  // A safety net against a runaway evaluation, not a limit of the model: an evaluation is
  // already bounded by world.duration and world.max_cells (about 3 minutes at most on one core
  // of the machine in docs/benchmarks.md). An evaluation stopped by it depends on the machine and
  // its load, so the default is generous (600 s failed evaluations on a loaded node); 0 turns it
  // off, for results that depend on nothing but the job.
  double wall_seconds = 3600.0;
  // Not a parameter: a flag polled before every step (a stop signal's); when it is true the
  // evaluation ends with SimulationInterrupted and has no result. nullptr: nothing is polled.
  // Results do not depend on it.
  const std::atomic<bool>* stop = nullptr;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"max_steps", "step budget of one evaluation (0: duration / dt)", "steps", 0, 2e9},
      max_steps);
    v(ParamInfo{"wall_seconds",
                "wall-clock budget of one evaluation (0: none); an evaluation over it depends on "
                "the machine's load",
                "s", 0, 1e7},
      wall_seconds);
  }
};

}  // namespace benthic
