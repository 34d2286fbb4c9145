#include "jobs/cli.hpp"

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "jobs/commands.hpp"

namespace benthic {
namespace {

// The subcommands, in the order --help lists them.
constexpr AddCommand commands[] = {
    add_validate_command, add_job_command,    add_reference_command, add_run_command,
    add_compare_command,  add_resume_command, add_info_command,      add_simulate_command,
    add_replay_command,   add_export_command, add_genome_command,    add_lineage_command,
    add_report_command,   add_plan_command,
};

constexpr const char* description =
    "benthic evolves artificial multicellular organisms in a 3D cell world: a seed cell in the "
    "mud under a sea, its cells driven by an evolved gene regulatory network, must survive as "
    "long as possible (Disset, Cussat-Blanc and Duthen's experiment, see SPEC.md). An "
    "experiment is described by a job file (TOML, see docs/job-file.md); the subcommands check, "
    "show and run jobs.";

constexpr const char* footer =
    "Examples:\n"
    "  benthic validate jobs/quickstart.toml\n"
    "  benthic job jobs/paper.toml --set evolution.population=50\n"
    "  benthic run jobs/quickstart.toml --out results/quickstart\n"
    "  mpirun -np 17 benthic run jobs/paper.toml --out results/paper   # 1 master, 16 workers\n"
    "  benthic resume results/paper\n"
    "  benthic info results/paper\n"
    "  benthic compare results/paper --plot figures/paper\n"
    "  benthic replay results/paper/runs/nm0-1.h5 --out best.h5 --png pictures\n"
    "  benthic export results/paper --what individuals > individuals.csv\n"
    "  benthic genome results/paper/runs/nm0-1.h5 --job-out job.toml > best.json\n"
    "  benthic lineage results/paper/runs/nm0-1.h5 --plot figures\n"
    "  benthic report results/paper --out paper.html\n"
    "\n"
    "Run `benthic SUBCOMMAND --help` for a subcommand's options.\n"
    "Exit status: 0 success, 1 the command failed (e.g. an invalid job), 2 a usage error.";

}  // namespace

void add_job_arguments(CLI::App& command, JobArguments& arguments) {
  command.add_option("JOB", arguments.path, "the job file (TOML), e.g. jobs/paper.toml")
      ->required();
  command
      .add_option(
          "--set", arguments.overrides,
          "override one key of the job: SECTION.KEY=VALUE, the value written as in TOML "
          "(--set world.seed_position=[0,-70,0]; strings and enum names may be bare: "
          "--set mechanics.radius_damping_mode=spring-to-base; --set preset=original-2016 "
          "changes the preset). Repeatable; it wins over the file, the file over the preset")
      ->type_name("SECTION.KEY=VALUE")
      ->allow_extra_args(false);
}

int run_commands(const std::vector<std::string>& args, const Console& console) {
  CLI::App app{description, "benthic"};
  app.footer(footer);
  app.set_version_flag("--version", std::string("benthic ") + BENTHIC_VERSION,
                       "print the program's version and exit");
  app.set_help_flag("-h,--help", "print this help and exit");
  app.require_subcommand(0, 1);  // none is reported below with the help, an unknown one by CLI11
  for (const AddCommand add : commands) add(app, console);

  try {
    // CLI11 takes the arguments reversed, without the program's name.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    if (!reversed.empty()) reversed.pop_back();
    app.parse(reversed);
    if (app.get_subcommands().empty()) {
      console.err << "benthic: a subcommand is required\n\n" << app.help();
      return exit_usage;
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e, console.out, console.err) == 0 ? 0 : exit_usage;
  } catch (const std::exception& e) {
    console.err << "benthic: " << e.what() << std::endl;
    return exit_failure;
  }
  return 0;
}

int run_cli(int argc, char** argv) {
  return run_commands(std::vector<std::string>(argv, argv + argc), Console{std::cout, std::cerr});
}

}  // namespace benthic
