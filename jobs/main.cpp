// benthic's entry point: the only place that initialises MPI (see jobs/cli.hpp).
#include "jobs/cli.hpp"

int main(int argc, char** argv) {
  return benthic::run_cli(argc, argv);
}
