// The subcommands of `benthic`. Each lives in its own jobs/command_<name>.cpp and registers itself
// on the application with add_<name>_command: its options, its --help text, and the callback that
// runs it. A callback reports failure by throwing; cli.cpp turns the exception into one message
// and a non-zero exit.
//
// Adding a subcommand: declare its add_<name>_command below and list it in `commands` in cli.cpp.
#pragma once

#include <mpi.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace benthic {

struct ConsoleOptions;

// What a subcommand is given to work with: where it prints (the process's console, or string
// streams in tests), and the communicator of the MPI farm it may spread evaluations over (this
// process its rank 0), as main() hands it down; none: every evaluation in this process.
struct Console {
  std::ostream& out;
  std::ostream& err;
  std::optional<MPI_Comm> farm = std::nullopt;
};

using AddCommand = void (*)(CLI::App& app, const Console& console);

void add_validate_command(CLI::App& app, const Console& console);
void add_job_command(CLI::App& app, const Console& console);
void add_reference_command(CLI::App& app, const Console& console);
void add_run_command(CLI::App& app, const Console& console);
void add_compare_command(CLI::App& app, const Console& console);
void add_resume_command(CLI::App& app, const Console& console);
void add_info_command(CLI::App& app, const Console& console);
void add_simulate_command(CLI::App& app, const Console& console);
void add_replay_command(CLI::App& app, const Console& console);
void add_export_command(CLI::App& app, const Console& console);
void add_genome_command(CLI::App& app, const Console& console);
void add_lineage_command(CLI::App& app, const Console& console);
void add_report_command(CLI::App& app, const Console& console);
void add_plan_command(CLI::App& app, const Console& console);
void add_watch_command(CLI::App& app, const Console& console);

// The job a subcommand works on: the JOB.toml positional and its repeatable --set overrides.
struct JobArguments {
  std::string path;
  std::vector<std::string> overrides;
};
void add_job_arguments(CLI::App& command, JobArguments& arguments);

// --quiet and --progress=lines|bar of the commands that evolve (jobs/cli/console_arguments.cpp).
void add_console_arguments(CLI::App& command, ConsoleOptions& options);

// Exit statuses: 0 success, 1 the command failed (an invalid job, ...), 2 a usage error.
inline constexpr int exit_failure = 1;
inline constexpr int exit_usage = 2;

// The whole command line on args (args[0] is the program's name); returns the exit status.
int run_commands(const std::vector<std::string>& args, const Console& console);

}  // namespace benthic
