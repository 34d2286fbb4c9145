#include "jobs/cli.hpp"

#include <iostream>

namespace benthic {

int run_cli(int, char**) {
  std::cerr << "benthic: command line not built yet\n";
  return 1;
}

}  // namespace benthic
