#include "jobs/farm/mpi_trajectories.hpp"

#include <iostream>
#include <stdexcept>

#include "io/messages.hpp"

namespace benthic {

MpiTrajectoryRecorder::MpiTrajectoryRecorder(MPI_Comm comm, const JobParams& job,
                                             const std::atomic<bool>* stop)
    : comm_(comm), fallback_(job, stop), outbox_(comm) {
  if (rank_in(comm_) != kMasterRank || size_of(comm_) < 2)
    throw std::invalid_argument(
        "MpiTrajectoryRecorder: needs rank 0 of a communicator with workers");
  in_hand_.resize(static_cast<std::size_t>(size_of(comm_)));
}

MpiTrajectoryRecorder::~MpiTrajectoryRecorder() {
  while (pending_ > 0)
    take(*wait_for_message(comm_, MPI_ANY_SOURCE, MessageKind::trajectory_done), false);
}

void MpiTrajectoryRecorder::record(TrajectoryTask task) {
  const int worker = next_worker_;
  next_worker_ = next_worker_ + 1 < size_of(comm_) ? next_worker_ + 1 : 1;
  outbox_.post(worker, MessageKind::trajectory, encode_trajectory(task));
  in_hand_[static_cast<std::size_t>(worker)].push_back(std::move(task));
  ++pending_;
  take_arrived();
}

void MpiTrajectoryRecorder::finish() {
  while (pending_ > 0)
    take(*wait_for_message(comm_, MPI_ANY_SOURCE, MessageKind::trajectory_done), true);
  outbox_.flush();
}

void MpiTrajectoryRecorder::take_arrived() {
  outbox_.collect();
  while (pending_ > 0) {
    const std::optional<ReceivedMessage> answer =
        receive_if_arrived(comm_, MPI_ANY_SOURCE, MessageKind::trajectory_done);
    if (!answer) return;
    take(*answer, true);
  }
}

void MpiTrajectoryRecorder::take(const ReceivedMessage& answer, bool fall_back) {
  std::deque<TrajectoryTask>& tasks = in_hand_.at(static_cast<std::size_t>(answer.source));
  if (tasks.empty()) return;  // answers nothing we sent: never trusted
  // A worker answers its trajectories in the order they were sent (MPI keeps it).
  TrajectoryTask task = std::move(tasks.front());
  tasks.pop_front();
  --pending_;
  std::string problem;
  try {
    problem = decode_trajectory_done(answer.body);
  } catch (const MessageError& e) {
    problem = e.what();
  }
  if (problem.empty() || !fall_back) return;
  std::cerr << "benthic: warning: rank " << answer.source << " did not write " << task.path << " ("
            << problem << "); recording it here\n";
  fallback_.record(std::move(task));
}

}  // namespace benthic
