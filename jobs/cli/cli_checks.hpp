// Checks of option values shared by the subcommands, with messages that print the value as it
// was written (CLI::NonNegativeNumber prints its upper bound, DBL_MAX, with 309 digits).
#pragma once

#include <CLI/CLI.hpp>

namespace benthic {

// A number >= 0: "must be a number >= 0, got -5".
CLI::Validator non_negative_number();

}  // namespace benthic
