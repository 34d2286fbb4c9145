// The master side of the MPI farm (docs/mpi-farm.md): an Evaluator whose tasks are evaluated by
// the worker ranks 1..N-1 of a communicator while rank 0, this process, runs the genetic
// algorithm. Dispatch is dynamic and task by task: submitted tasks wait in a FIFO queue and go to
// whichever worker has room, so that evaluation times differing by orders of magnitude (an
// organism that dies at once against one that lives the whole duration) never leave a worker idle
// while another has a backlog. A worker holds at most two tasks, the one it computes and the next:
// it then never waits for the master's round trip between two evaluations (which matters for
// evaluations of a few milliseconds). The second task is given only while the queue holds a task
// for every worker, so that the end of a generation is still spread over all workers.
#pragma once

#include <mpi.h>

#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "evo/evaluator.hpp"
#include "io/job/job_params.hpp"
#include "jobs/farm/mpi_session.hpp"

namespace benthic {

class MpiEvaluator final : public Evaluator {
 public:
  // Sends `job` to every worker of `comm` (whose rank 0 is this process; it needs at least one
  // worker). `stop_requested` is asked while waiting for results: once it says true,
  // next_result() returns nullopt.
  // `tasks_per_worker` (1 or more) is how many tasks a worker may hold.
  MpiEvaluator(MPI_Comm comm, const JobParams& job, std::function<bool()> stop_requested,
               int tasks_per_worker = 2);
  // Waits for the results of the tasks the workers are computing and drops them, so that every
  // worker is idle again, ready for another job or for shutdown. Queued tasks are dropped.
  ~MpiEvaluator() override;
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  void submit(EvaluationTask task) override;
  // The next result to arrive, from any worker; nullopt when nothing is in flight or a stop was
  // requested while waiting.
  std::optional<EvaluationOutcome> next_result() override;
  // Queued plus sent to the workers.
  std::size_t in_flight() const override { return queue_.size() + sent_; }

  int worker_count() const { return static_cast<int>(assignments_.size()) - 1; }

 private:
  // What a worker is evaluating: enough to name the result whatever the worker answers.
  struct Assignment {
    std::size_t run = 0;
    GenomeId genome_id = kNoGenome;
    std::size_t descriptor_dimension = 0;  // of a failed evaluation's descriptor
  };

  void dispatch();
  void send_next_task(int worker);
  // The oldest task sent to `worker`, which its next result answers (MPI keeps the order of the
  // messages between two ranks), taken off its list.
  Assignment take_oldest(int worker);
  EvaluationOutcome outcome_of(int worker, const Assignment& task, std::string_view body) const;

  MPI_Comm comm_;
  std::function<bool()> stop_requested_;
  std::size_t tasks_per_worker_;
  std::deque<EvaluationTask> queue_;
  std::vector<std::deque<Assignment>> assignments_;  // by rank, oldest first; rank 0 has none
  std::size_t sent_ = 0;                             // tasks sent, their results not yet in
  Outbox outbox_;  // the job and the tasks, on their way to the workers
};

// Tells every worker of `comm` to leave its loop. Called once by main() on rank 0 when its
// command ends, whatever the command and its outcome, after every MpiEvaluator is destroyed.
void shut_down_workers(MPI_Comm comm);

}  // namespace benthic
