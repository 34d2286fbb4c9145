// The `benthic` command line: parses the subcommand and its options, dispatches, and turns every
// error into one clear message and a non-zero exit.
#pragma once

namespace benthic {

int run_cli(int argc, char** argv);

}  // namespace benthic
