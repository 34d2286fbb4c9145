// Chooses how evaluations are computed: in this process (no MPI, or a single rank), or on the
// worker ranks of the MPI farm (rank 0 being the master).
#pragma once

#include <mpi.h>

#include <functional>
#include <memory>
#include <optional>
#include <ostream>

#include "evo/evaluator.hpp"
#include "io/job/job_params.hpp"
#include "jobs/store/champion_trajectories.hpp"

namespace benthic {

// With a `farm` communicator of N > 1 processes (its rank 0 calling), the MPI farm: the job goes
// to the N - 1 workers, which evaluate while this process runs the GA (jobs/farm/mpi_evaluator.hpp).
// Otherwise (no farm, or one rank) the serial evaluator. `stop_requested` lets a blocking wait
// for results give up early (SIGTERM, SIGUSR1): the evaluator's next_result() then returns
// nullopt.
std::unique_ptr<Evaluator> make_evaluator(const JobParams& job, std::optional<MPI_Comm> farm,
                                          std::function<bool()> stop_requested);

// Where champion trajectories are recorded: by the workers of a `farm` of N > 1 processes (make
// it after make_evaluator, which sent them the job), else in this process.
std::unique_ptr<TrajectoryRecorder> make_trajectory_recorder(const JobParams& job,
                                                             std::optional<MPI_Comm> farm);

// The number of processes taking part (1 without a farm).
int process_count(std::optional<MPI_Comm> farm);

}  // namespace benthic
