#include "jobs/farm/mpi_worker.hpp"

#include <exception>
#include <stdexcept>

#include "io/messages.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/farm/mpi_session.hpp"
#include "jobs/store/trajectory_recording.hpp"

namespace benthic {

std::string WorkerJob::accept_job(std::string_view body) {
  try {
    const JobParams job = decode_job(body);
    world_ = job.world;
    budget_ = job.guards;  // no stop flag: stopping is the master's decision
    return "";
  } catch (const std::exception& e) {
    world_.reset();
    missing_job_ = std::string("refused the job: ") + e.what();
    return missing_job_;
  }
}

std::string WorkerJob::answer_task(std::string_view body) const {
  EvaluationOutcome outcome;
  std::size_t dimension = 0;  // the task's, once it is decoded
  auto fail = [&](const std::string& reason) {
    outcome.evaluation =
        failed_evaluation("rank " + std::to_string(rank_) + ": " + reason, dimension);
  };
  try {
    const EvaluationTask task = decode_task(body);
    outcome.run = task.run;
    outcome.genome_id = task.genome_id;
    dimension = task.descriptor_dimension;
    if (!world_) throw std::runtime_error(missing_job_);
    outcome.evaluation = evaluate_genome(*world_, task.genome, task.descriptor, budget_);
  } catch (const std::exception& e) {
    fail(e.what());
  } catch (...) {
    fail("the evaluation threw something that is not a std::exception");
  }
  return encode_result(outcome);
}

std::string WorkerJob::answer_trajectory(std::string_view body) const {
  std::string problem;
  try {
    const TrajectoryTask task = decode_trajectory(body);
    if (!world_) throw std::runtime_error(missing_job_);
    record_trajectory(task.path, *world_, task.genome, task.interval, task.info, budget_);
  } catch (const std::exception& e) {
    problem = "rank " + std::to_string(rank_) + ": " + e.what();
  }
  return encode_trajectory_done(problem);
}

void run_worker(MPI_Comm comm, std::ostream& warnings) {
  const int rank = rank_in(comm);
  auto warn = [&](const std::string& text) {
    // One write per line, so that lines from several ranks do not interleave.
    warnings << ("benthic rank " + std::to_string(rank) + ": warning: " + text + "\n")
             << std::flush;
  };
  WorkerJob job(rank);
  for (;;) {
    const ReceivedMessage message = *wait_for_message(comm, kMasterRank, std::nullopt);
    switch (static_cast<MessageKind>(message.tag)) {
      case MessageKind::job:
        if (const std::string problem = job.accept_job(message.body); !problem.empty())
          warn(problem);
        break;
      case MessageKind::task:
        // Sent before the next evaluation starts: a large result is taken only when the master
        // looks for it, and the master, which serves every worker, must never wait for a worker
        // that is computing.
        send_message(comm, kMasterRank, MessageKind::result, job.answer_task(message.body));
        break;
      case MessageKind::trajectory:
        send_message(comm, kMasterRank, MessageKind::trajectory_done,
                     job.answer_trajectory(message.body));
        break;
      case MessageKind::shutdown:
        return;
      default:
        warn("ignored a message of unknown kind " + std::to_string(message.tag));
        break;
    }
  }
}

}  // namespace benthic
