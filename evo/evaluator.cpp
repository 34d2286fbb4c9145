#include "evo/evaluator.hpp"

#include <exception>

#include "engine/world/simulate.hpp"

namespace benthic {

Evaluation evaluate_genome(const WorldParams& world, const Genome& genome, Descriptor descriptor,
                           const EvaluationGuards& guards) {
  Evaluation e;
  try {
    const SimulationResult r =
        simulate(world, genome, nullptr, {guards.max_steps, guards.wall_seconds});
    e.seconds = r.wall_seconds;
    e.descriptor = descriptor_values(r.descriptors, descriptor);
    if (r.failed) {
      e.failed = true;
      e.failure_reason = r.failure;
      e.survival = 0.0;
    } else {
      e.survival = r.survival;
    }
  } catch (const std::exception& ex) {
    // A genome that cannot even be simulated (e.g. it does not fit the world's GRN) still gets a
    // descriptor of the right size, so that novelty can be scored for its run.
    e.failed = true;
    e.failure_reason = std::string("evaluation threw: ") + ex.what();
    e.survival = 0.0;
    Descriptors empty;
    empty.nm2.assign(
        static_cast<std::size_t>(5 * world.descriptors.image_size * world.descriptors.image_size),
        0.0);
    e.descriptor = descriptor_values(empty, descriptor);
  }
  return e;
}

std::optional<EvaluationOutcome> SerialEvaluator::next_result() {
  if (queue_.empty()) return std::nullopt;
  EvaluationTask task = std::move(queue_.front());
  queue_.pop_front();
  return EvaluationOutcome{task.run, task.genome_id,
                           evaluate_genome(world_, task.genome, task.descriptor, guards_)};
}

}  // namespace benthic
