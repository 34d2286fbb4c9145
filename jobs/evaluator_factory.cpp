#include "jobs/evaluator_factory.hpp"

#include <optional>

#include "jobs/mpi_evaluator.hpp"
#include "jobs/mpi_session.hpp"

namespace benthic {
namespace {

// The processes of this launch: the world of the MPI session main() opened, if it opened one.
// Only main() initialises MPI, so an active MPI here is that session's.
std::optional<MPI_Comm> launch_communicator() {
  if (!mpi_is_active()) return std::nullopt;
  return MPI_COMM_WORLD;
}

}  // namespace

EvaluationGuards guards_of(const JobParams& job) {
  return {job.guards.max_steps, job.guards.wall_seconds};
}

std::unique_ptr<Evaluator> make_evaluator(const JobParams& job,
                                          std::function<bool()> stop_requested, std::ostream&) {
  const std::optional<MPI_Comm> comm = launch_communicator();
  if (comm && size_of(*comm) > 1)
    return std::make_unique<MpiEvaluator>(*comm, job, std::move(stop_requested));
  return std::make_unique<SerialEvaluator>(job.world, guards_of(job));
}

int process_count() {
  const std::optional<MPI_Comm> comm = launch_communicator();
  return comm ? size_of(*comm) : 1;
}

}  // namespace benthic
