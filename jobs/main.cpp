// benthic's entry point: the only place that initialises MPI. Started by mpirun, rank 0 runs the
// command line and the other ranks serve it as the farm's workers until it ends (whatever the
// command and however it ends), so that every rank leaves main() normally. Started alone, MPI is
// never initialised (docs/mpi-farm.md). This is the one place that names MPI_COMM_WORLD: the
// farm works on whatever communicator it is handed.
#include <cstdlib>
#include <exception>
#include <iostream>

#include "io/h5/error.hpp"
#include "jobs/cli/cli.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/farm/mpi_evaluator.hpp"
#include "jobs/farm/mpi_session.hpp"
#include "jobs/farm/mpi_worker.hpp"
#include "jobs/cli/stop_signal.hpp"

namespace {

// True when mpirun / mpiexec / srun started this process (Open MPI's OMPI_COMM_WORLD_SIZE, PMI's
// PMI_SIZE, PMIx's PMIX_RANK). Without a launcher benthic never touches MPI, so that `benthic
// validate` and friends start instantly.
bool launched_by_mpi_launcher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

// run_cli turns every error into a message and a status; anything else still ends the command.
int run_cli_no_matter_what(int argc, char** argv, MPI_Comm farm) {
  try {
    return benthic::run_cli(argc, argv, farm);
  } catch (const std::exception& e) {
    std::cerr << "benthic: " << e.what() << std::endl;
  } catch (...) {
    std::cerr << "benthic: unexpected error" << std::endl;
  }
  return benthic::exit_failure;
}

}  // namespace

int main(int argc, char** argv) {
  benthic::h5::silence_error_printing();  // first of all HDF5 calls (io/h5/error.hpp)
  if (!launched_by_mpi_launcher()) return benthic::run_cli(argc, argv);

  const benthic::MpiSession mpi(argc, argv);
  const MPI_Comm launch = MPI_COMM_WORLD;  // every process of the launch is the farm
  if (benthic::rank_in(launch) != benthic::kMasterRank) {
    // mpirun forwards SIGTERM and SIGUSR1 to every rank; stopping is the master's decision, so
    // a worker only notes them and goes on until the master says shut down.
    benthic::install_stop_signals();
    benthic::run_worker(launch, std::cerr);
    return 0;
  }
  const int status = run_cli_no_matter_what(argc, argv, launch);
  benthic::shut_down_workers(launch);
  return status;
}
