// `benthic job JOB.toml [--set k=v]... [--json]`: the fully resolved job, every key with its
// origin.
#include <memory>

#include <CLI/CLI.hpp>

#include "io/job/job_file.hpp"
#include "jobs/cli/commands.hpp"

namespace benthic {

void add_job_command(CLI::App& app, const Console& console) {
  CLI::App* command =
      app.add_subcommand("job", "print the fully resolved job, every key with its origin");
  command->footer(
      "Prints every parameter of every section as TOML, each followed by a comment naming where "
      "its value came from: preset (the preset's default), file (the job file) or command line "
      "(--set). The output is itself a job file that gives the same parameters. The job is "
      "validated first, as by `benthic validate`.");
  struct Arguments {
    JobArguments job;
    bool json = false;
  };
  auto arguments = std::make_shared<Arguments>();
  add_job_arguments(*command, arguments->job);
  command->add_flag("--json", arguments->json,
                    "print JSON instead: {\"job\": values by section, \"origins\": the same keys, "
                    "each with its origin}");
  command->callback([arguments, console] {
    const ResolvedJob job = load_job(arguments->job.path, arguments->job.overrides);
    if (arguments->json)
      console.out << job_to_json_value(job).dump(2) << "\n";
    else
      console.out << job_to_toml(job);
  });
}

}  // namespace benthic
