#include "jobs/farm/evaluator_factory.hpp"

#include <deque>

#include "engine/world/simulate.hpp"

#include "jobs/farm/mpi_evaluator.hpp"
#include "jobs/farm/mpi_session.hpp"
#include "jobs/farm/mpi_trajectories.hpp"
#include "jobs/cli/stop_signal.hpp"

namespace benthic {
namespace {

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

std::unique_ptr<Evaluator> make_evaluator(const JobParams& job, std::optional<MPI_Comm> farm,
                                          std::function<bool()> stop_requested) {
  if (farm && size_of(*farm) > 1)
    return std::make_unique<MpiEvaluator>(*farm, job, std::move(stop_requested));
  EvaluationBudget budget = job.guards;
  budget.stop = stop_flag();  // a stop signal ends the evaluation at its next step
  return std::make_unique<InterruptibleSerialEvaluator>(job.world, budget);
}

std::unique_ptr<TrajectoryRecorder> make_trajectory_recorder(const JobParams& job,
                                                             std::optional<MPI_Comm> farm) {
  // A trajectory this process records stops at a stop signal, as its evaluations do.
  if (farm && size_of(*farm) > 1)
    return std::make_unique<MpiTrajectoryRecorder>(*farm, job, stop_flag());
  return std::make_unique<LocalTrajectoryRecorder>(job, stop_flag());
}

int process_count(std::optional<MPI_Comm> farm) {
  return farm ? size_of(*farm) : 1;
}

}  // namespace benthic
