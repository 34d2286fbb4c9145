// `benthic validate JOB.toml [--set k=v]...`: checks a job and says how many runs it expands into.
#include <memory>

#include <CLI/CLI.hpp>

#include "io/job/job_file.hpp"
#include "jobs/cli/commands.hpp"

namespace benthic {
namespace {

std::string counted(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace

void add_validate_command(CLI::App& app, const Console& console) {
  CLI::App* command =
      app.add_subcommand("validate", "check a job file: every error at once, or the runs it makes");
  command->footer(
      "Prints \"JOB: valid (N runs: C conditions \u00d7 R runs_per_condition)\" and exits with 0, "
      "or lists every problem and exits with 1: TOML syntax, unknown sections and keys (with the "
      "closest valid name), wrong types, values out of range, lists of the wrong length, unknown "
      "enum values or preset, then the checks across keys; each with its file, line and key.");
  auto job = std::make_shared<JobArguments>();
  add_job_arguments(*command, *job);
  command->callback([job, console] {
    const auto& experiment = load_job(job->path, job->overrides).params.experiment;
    const std::size_t conditions = experiment.conditions.size();
    const auto runs = static_cast<std::size_t>(experiment.runs_per_condition);
    console.out << job->path << ": valid (" << counted(conditions * runs, "run") << ": "
                << counted(conditions, "condition") << " \u00d7 " << runs
                << " runs_per_condition)\n";
  });
}

}  // namespace benthic
