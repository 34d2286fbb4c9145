// The options of `benthic run` and `benthic resume` that choose how progress is printed.
#include <CLI/CLI.hpp>
#include <map>

#include "jobs/cli/commands.hpp"
#include "jobs/cli/console_progress.hpp"

namespace benthic {

void add_console_arguments(CLI::App& command, ConsoleOptions& options) {
  command.add_flag("--quiet,-q", options.quiet,
                   "print only the overall progress lines (runs done, evaluations per second, "
                   "time left), not a line per generation of each run");
  const std::map<std::string, ProgressStyle> styles{{"lines", ProgressStyle::lines},
                                                    {"bar", ProgressStyle::bar}};
  command
      .add_option("--progress", options.style,
                  "lines: a time-stamped line per generation of each run and overall lines "
                  "(the default); bar: one progress bar rewritten in place")
      ->transform(CLI::CheckedTransformer(styles, CLI::ignore_case))
      ->type_name("lines|bar");
}

}  // namespace benthic
