#include "jobs/evaluator_factory.hpp"

#include <deque>
#include <optional>

#include "engine/world/simulate.hpp"

#include "jobs/mpi_evaluator.hpp"
#include "jobs/mpi_session.hpp"
#include "jobs/stop_signal.hpp"

namespace benthic {
namespace {

// The processes of this launch: the world of the MPI session main() opened, if it opened one.
// Only main() initialises MPI, so an active MPI here is that session's.
std::optional<MPI_Comm> launch_communicator() {
  if (!mpi_is_active()) return std::nullopt;
  return MPI_COMM_WORLD;
}

// The serial evaluator, but an evaluation interrupted by a stop signal (its budget's stop flag,
// SimulationInterrupted) is dropped: next_result() returns nullopt and the task stays queued,
// never recorded, so that resume evaluates it again from the checkpoint.
class InterruptibleSerialEvaluator final : public Evaluator {
 public:
  InterruptibleSerialEvaluator(const WorldParams& world, const EvaluationBudget& budget)
      : world_(world), budget_(budget) {}
  void submit(EvaluationTask task) override { queue_.push_back(std::move(task)); }
  std::optional<EvaluationOutcome> next_result() override {
    if (queue_.empty()) return std::nullopt;
    const EvaluationTask& task = queue_.front();
    try {
      EvaluationOutcome outcome{task.run, task.genome_id,
                                evaluate_genome(world_, task.genome, task.descriptor, budget_)};
      queue_.pop_front();
      return outcome;
    } catch (const SimulationInterrupted&) {
      return std::nullopt;
    }
  }
  std::size_t in_flight() const override { return queue_.size(); }

 private:
  WorldParams world_;
  EvaluationBudget budget_;
  std::deque<EvaluationTask> queue_;
};

}  // namespace

std::unique_ptr<Evaluator> make_evaluator(const JobParams& job,
                                          std::function<bool()> stop_requested, std::ostream&) {
  const std::optional<MPI_Comm> comm = launch_communicator();
  if (comm && size_of(*comm) > 1)
    return std::make_unique<MpiEvaluator>(*comm, job, std::move(stop_requested));
  EvaluationBudget budget = job.guards;
  budget.stop = stop_flag();  // a stop signal ends the evaluation at its next step
  return std::make_unique<InterruptibleSerialEvaluator>(job.world, budget);
}

int process_count() {
  const std::optional<MPI_Comm> comm = launch_communicator();
  return comm ? size_of(*comm) : 1;
}

}  // namespace benthic
