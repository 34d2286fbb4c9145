// The `benthic` command line: parses the subcommand and its options, dispatches, and turns every
// error into one clear message and a non-zero exit.
#pragma once

#include <mpi.h>

#include <optional>

namespace benthic {

// `farm`: the communicator main() hands down, this process its rank 0, on which `run` and
// `resume` spread their evaluations; none (MPI not started): every evaluation in this process.
int run_cli(int argc, char** argv, std::optional<MPI_Comm> farm = std::nullopt);

}  // namespace benthic
