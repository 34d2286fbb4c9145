// An evaluation: a genome's organism developing from its seed until a stop condition (SPEC.md
// §1), with its behaviour descriptors (§7). A pure function of (parameters, genome), the world
// seed being a parameter (§8); only `wall_seconds` varies between calls.
#pragma once

#include <string>

#include "engine/core/param_info.hpp"
#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"
#include "engine/world/descriptors.hpp"
#include "engine/world/evaluation_budget.hpp"
#include "engine/world/recorder.hpp"

namespace benthic {

enum class StopReason { extinct, too_many_cells, duration, step_budget, wall_budget, numerical };
inline constexpr EnumNames<StopReason, 6> enum_names(StopReason) {
  return {{{"extinct", StopReason::extinct},
           {"too-many-cells", StopReason::too_many_cells},
           {"duration", StopReason::duration},
           {"step-budget", StopReason::step_budget},
           {"wall-budget", StopReason::wall_budget},
           {"numerical-error", StopReason::numerical}}};
}

struct SimulationResult {
  double survival = 0;  // the clock when the run stopped (the fitness)
  StopReason stop = StopReason::extinct;
  int steps = 0;
  int max_cells = 0;
  Descriptors descriptors;
  double wall_seconds = 0;
  // Over budget or numerically broken: the evaluation must not be trusted (survival is kept
  // for diagnosis; the GA records such an evaluation as failed with survival 0).
  bool failed = false;
  std::string failure;
};

// Thrown by simulate() when the budget's stop flag is set at a step: the evaluation has no
// result. Not a std::exception, so that no `catch (std::exception&)` turns it into a failed
// evaluation.
struct SimulationInterrupted {};

SimulationResult simulate(const WorldParams& params, const Genome& genome,
                          Recorder* recorder = nullptr, const EvaluationBudget& budget = {});

}  // namespace benthic
