#include "jobs/farm/mpi_evaluator.hpp"

#include <stdexcept>
#include <string>

#include "io/messages.hpp"

namespace benthic {
MpiEvaluator::MpiEvaluator(MPI_Comm comm, const JobParams& job,
                           std::function<bool()> stop_requested, int tasks_per_worker)
    : comm_(comm),
      stop_requested_(std::move(stop_requested)),
      tasks_per_worker_(static_cast<std::size_t>(tasks_per_worker)),
      outbox_(comm) {
  if (rank_in(comm_) != kMasterRank || size_of(comm_) < 2)
    throw std::invalid_argument("MpiEvaluator: needs rank 0 of a communicator with workers");
  if (tasks_per_worker < 1) throw std::invalid_argument("MpiEvaluator: tasks_per_worker < 1");
  assignments_.resize(static_cast<std::size_t>(size_of(comm_)));
  const std::string body = encode_job(job);
  for (int worker = 1; worker < size_of(comm_); ++worker)
    outbox_.post(worker, MessageKind::job, body);
}

MpiEvaluator::~MpiEvaluator() {
  while (sent_ > 0) {
    const ReceivedMessage message = *wait_for_message(comm_, MPI_ANY_SOURCE, MessageKind::result);
    if (!assignments_.at(message.source).empty()) take_oldest(message.source);
  }
}

void MpiEvaluator::submit(EvaluationTask task) {
  queue_.push_back(std::move(task));
  dispatch();
}

void MpiEvaluator::dispatch() {
  const std::size_t workers = static_cast<std::size_t>(worker_count());
  // Level by level: every worker its first task before any its second.
  for (std::size_t held = 0; held < tasks_per_worker_; ++held) {
    for (int worker = 1; worker <= worker_count(); ++worker) {
      if (queue_.empty() || (held > 0 && queue_.size() < workers)) return;
      if (assignments_[worker].size() == held) send_next_task(worker);
    }
  }
}

void MpiEvaluator::send_next_task(int worker) {
  const EvaluationTask& task = queue_.front();
  outbox_.post(worker, MessageKind::task, encode_task(task));
  assignments_[worker].push_back(Assignment{task.run, task.genome_id, task.descriptor_dimension});
  ++sent_;
  queue_.pop_front();
}

MpiEvaluator::Assignment MpiEvaluator::take_oldest(int worker) {
  const Assignment oldest = assignments_[worker].front();
  assignments_[worker].pop_front();
  --sent_;
  return oldest;
}

std::optional<EvaluationOutcome> MpiEvaluator::next_result() {
  if (in_flight() == 0) return std::nullopt;
  for (;;) {
    const std::optional<ReceivedMessage> message =
        wait_for_message(comm_, MPI_ANY_SOURCE, MessageKind::result, stop_requested_);
    if (!message) return std::nullopt;
    const int worker = message->source;
    if (assignments_.at(worker).empty()) continue;  // answers nothing we sent: never trusted
    const Assignment task = take_oldest(worker);
    dispatch();  // the worker has room again: fill it before decoding and applying this result
    outbox_.collect();
    return outcome_of(worker, task, message->body);
  }
}

EvaluationOutcome MpiEvaluator::outcome_of(int worker, const Assignment& task,
                                           std::string_view body) const {
  const std::string from = "rank " + std::to_string(worker) + ": ";
  // The result is named by what was sent, not by what came back.
  EvaluationOutcome outcome{task.run, task.genome_id, {}};
  try {
    const EvaluationOutcome answer = decode_result(body);
    outcome.evaluation = answer.evaluation;
    if (!answer.evaluation.failed && (answer.run != task.run || answer.genome_id != task.genome_id))
      outcome.evaluation = failed_evaluation(from + "answered for genome " +
                                                 std::to_string(value_of(answer.genome_id)) +
                                                 " of run " + std::to_string(answer.run),
                                             task.descriptor_dimension);
  } catch (const MessageError& e) {
    outcome.evaluation = failed_evaluation(from + e.what(), task.descriptor_dimension);
  }
  // A failure the worker could not give the run's dimension (its task did not decode).
  Evaluation& evaluation = outcome.evaluation;
  if (evaluation.failed && evaluation.descriptor.size() != task.descriptor_dimension)
    evaluation = failed_evaluation(std::move(evaluation.failure_reason), task.descriptor_dimension);
  if (evaluation.failed) evaluation.survival = 0.0;
  return outcome;
}

void shut_down_workers(MPI_Comm comm) {
  Outbox outbox(comm);  // every worker at once; taken by the time it goes out of scope
  for (int worker = 1; worker < size_of(comm); ++worker)
    outbox.post(worker, MessageKind::shutdown, encode_shutdown());
}

}  // namespace benthic
