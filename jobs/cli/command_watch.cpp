// `benthic watch DIR... [--interval S]`: the progress table of `benthic info DIR...`, refreshed
// until no run is running any more. On a terminal the table is redrawn in place; elsewhere (a
// log file, a pipe) a new table is printed each interval, stamped with the time.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "jobs/cli/commands.hpp"
#include "jobs/monitor/event_log.hpp"
#include "jobs/monitor/progress_table.hpp"

namespace benthic {
namespace {

struct WatchArguments {
  std::vector<std::string> paths;
  double interval = 10;
};

std::vector<DirectoryProgress> read_all(const std::vector<std::filesystem::path>& directories) {
  std::vector<DirectoryProgress> all;
  for (const std::filesystem::path& dir : directories) all.push_back(read_directory_progress(dir));
  return all;
}

}  // namespace

void add_watch_command(CLI::App& app, const Console& console) {
  auto args = std::make_shared<WatchArguments>();
  CLI::App* command = app.add_subcommand(
      "watch", "follow running experiments: their progress table, refreshed until they end");
  command->footer(
      "Print the table of `benthic info DIR...` (a row per run: status, generations, best "
      "survival so far, evaluations per second, elapsed, time left) every --interval seconds "
      "until no run of any directory is running. On a terminal the table is redrawn in place; "
      "otherwise a new one is printed each time, after a line with the UTC time. A directory of "
      "experiment directories (an array job's) stands for each of them.\n\n"
      "Exit status 0 when every run finished; 1 when they ended otherwise (stopped by a signal, "
      "failed, or killed: `benthic resume DIR` continues them).\n"
      "Examples:\n"
      "  benthic watch results/paper\n"
      "  benthic watch results/array/task-* --interval 60");
  command->add_option("DIR", args->paths, "experiment directories (or directories of them)")
      ->required();
  command->add_option("--interval", args->interval, "seconds between refreshes (default 10)")
      ->check(CLI::PositiveNumber)
      ->type_name("S");
  command->callback([args, console] {
    const std::vector<std::filesystem::path> directories =
        experiment_directories({args->paths.begin(), args->paths.end()});
    const bool terminal = &console.out == &std::cout && ::isatty(STDOUT_FILENO);
    for (;;) {
      const std::vector<DirectoryProgress> all = read_all(directories);
      if (terminal) console.out << "\033[H\033[2J";  // home, clear the screen
      console.out << utc_timestamp().substr(0, 19) << "Z\n" << progress_table(all);
      if (!terminal) console.out << '\n';
      console.out << std::flush;
      if (all_ended(all)) {
        if (all_finished(all)) return;
        throw std::runtime_error(
            "the runs ended, but not all of them finished (see the table); continue them with "
            "`benthic resume DIR`");
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(args->interval));
    }
  });
}

}  // namespace benthic
