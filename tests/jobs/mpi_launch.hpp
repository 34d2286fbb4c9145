// For the tests that run under mpirun: whether a launcher started this process, as jobs/main.cpp
// asks it (the tests may name MPI_COMM_WORLD; the library never does).
#pragma once

#include <cstdlib>

namespace benthic::testing {

inline bool launched_by_mpi_launcher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

}  // namespace benthic::testing
