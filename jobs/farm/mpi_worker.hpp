// The worker side of the MPI farm (docs/mpi-farm.md): ranks 1..N-1 take the job from the master,
// evaluate the tasks it sends one at a time, and return when it says shut down. A worker never
// crashes the farm: whatever goes wrong with a task comes back as a failed evaluation.
#pragma once

#include <mpi.h>

#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "evo/evaluator.hpp"

namespace benthic {

// What a worker knows of the job and how it answers a task, MPI aside (tests drive it in one
// process): the world and guards of the last job message, or why it has none.
class WorkerJob {
 public:
  explicit WorkerJob(int rank) : rank_(rank) {}

  // Takes a job message, replacing any previous job. Returns "" or, when the body cannot be
  // decoded or the job is invalid, the problem; every task is then answered with a failed
  // evaluation that names it.
  std::string accept_job(std::string_view body);

  // The result message answering a task message. Whatever escapes the decoding or the
  // evaluation becomes a failed evaluation (survival 0) whose reason starts with "rank N: ", its
  // descriptor the task's dimension of zeros (empty when the task did not decode: the master then
  // gives it the run's dimension).
  std::string answer_task(std::string_view body) const;

  // The answer to a trajectory message: simulates the champion again and writes its files; ""
  // when written, otherwise why not (the master then records it itself).
  std::string answer_trajectory(std::string_view body) const;

 private:
  int rank_;
  std::optional<WorldParams> world_;
  EvaluationBudget budget_;
  std::string missing_job_ = "no job received before the first task";
};

// Serves the master (rank 0 of `comm`) until it sends shutdown. Only warnings are printed, to
// `warnings`, each prefixed with the rank (a job message that cannot be used).
void run_worker(MPI_Comm comm, std::ostream& warnings);

}  // namespace benthic
