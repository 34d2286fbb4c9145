#include "jobs/evaluator_factory.hpp"

namespace benthic {

EvaluationGuards guards_of(const JobParams& job) {
  return {job.guards.max_steps, job.guards.wall_seconds};
}

std::unique_ptr<Evaluator> make_evaluator(const JobParams& job, std::function<bool()>,
                                          std::ostream&) {
  return std::make_unique<SerialEvaluator>(job.world, guards_of(job));
}

int process_count() {
  return 1;
}

}  // namespace benthic
