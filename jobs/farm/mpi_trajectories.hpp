// Champion trajectories recorded by the farm's workers (docs/mpi-farm.md): the master hands each
// to the next worker in turn, behind the evaluations that worker holds, and goes on scoring and
// breeding; the worker simulates the genome again and writes the trajectory's files. The master
// thus never simulates while the workers wait. A worker that could not write one (a directory it
// cannot see) says why, and the master records it itself.
#pragma once

#include <mpi.h>

#include <deque>
#include <vector>

#include "jobs/store/champion_trajectories.hpp"
#include "jobs/farm/mpi_session.hpp"

namespace benthic {

class MpiTrajectoryRecorder final : public TrajectoryRecorder {
 public:
  // `comm`'s rank 0 is this process; its workers already hold `job` (an MpiEvaluator sent it).
  // `stop` ends a trajectory this process records itself (LocalTrajectoryRecorder); the
  // workers' have none: stopping is the master's decision.
  MpiTrajectoryRecorder(MPI_Comm comm, const JobParams& job, const std::atomic<bool>* stop);
  // Waits for the workers' answers, recording nothing itself: a missing trajectory is recorded
  // again on resume.
  ~MpiTrajectoryRecorder() override;
  MpiTrajectoryRecorder(const MpiTrajectoryRecorder&) = delete;
  MpiTrajectoryRecorder& operator=(const MpiTrajectoryRecorder&) = delete;

  void record(TrajectoryTask task) override;
  void finish() override;

 private:
  // Takes one worker's answer; with `fall_back`, records what it could not.
  void take(const ReceivedMessage& answer, bool fall_back);
  void take_arrived();

  MPI_Comm comm_;
  LocalTrajectoryRecorder fallback_;  // what a worker could not record
  int next_worker_ = 1;
  std::vector<std::deque<TrajectoryTask>> in_hand_;  // by rank, oldest first
  std::size_t pending_ = 0;
  Outbox outbox_;
};

}  // namespace benthic
