// Chooses how evaluations are computed: in this process (no MPI, or a single rank), or on the
// worker ranks of the MPI farm (rank 0 being the master).
#pragma once

#include <functional>
#include <memory>
#include <ostream>

#include "evo/evaluator.hpp"
#include "io/job_params.hpp"

namespace benthic {

// Under mpirun with N > 1 processes (rank 0 calling), the MPI farm: the job goes to the N - 1
// workers, which evaluate while this process runs the GA (jobs/mpi_evaluator.hpp). Otherwise (no
// MPI, or one rank) the serial evaluator. `stop_requested` lets a blocking wait for results give
// up early (SIGTERM, SIGUSR1): the evaluator's next_result() then returns nullopt.
std::unique_ptr<Evaluator> make_evaluator(const JobParams& job,
                                          std::function<bool()> stop_requested, std::ostream& log);

// The number of processes taking part (1 without MPI).
int process_count();

}  // namespace benthic
