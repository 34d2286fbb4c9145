#include "jobs/cli/cli.hpp"

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>

#include "io/h5/store_error.hpp"
#include "jobs/cli/cli_checks.hpp"
#include "jobs/cli/commands.hpp"

namespace benthic {
namespace {

// The subcommands, in the order --help lists them.
constexpr AddCommand commands[] = {
    add_validate_command, add_job_command,    add_reference_command, add_run_command,
    add_compare_command,  add_resume_command, add_info_command,      add_simulate_command,
    add_replay_command,   add_export_command, add_genome_command,    add_lineage_command,
    add_report_command,   add_plan_command,   add_watch_command,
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

bool mentions_no_space(const std::string& text) {
  return text.find("No space left on device") != std::string::npos ||
         text.find("Disk quota exceeded") != std::string::npos ||
         text.find("errno = 28,") != std::string::npos;
}

// The experiment directory `file` belongs to: the nearest one above it with a lock file.
std::optional<std::filesystem::path> experiment_directory_of(const std::filesystem::path& file) {
  std::error_code error;
  for (std::filesystem::path dir = file.parent_path(); !dir.empty() && dir != dir.root_path();
       dir = dir.parent_path())
    if (std::filesystem::exists(dir / ".benthic.lock", error)) return dir;
  return std::nullopt;
}

// One line for a full disk (or quota), naming the file and saying what to do; nullopt for any
// other failure. Everything is written atomically or through a run file's mirror, so a write
// that failed loses nothing stored before it.
std::optional<std::string> out_of_space_message(const std::exception& e) {
  std::filesystem::path file;
  if (const auto* store = dynamic_cast<const StoreError*>(&e)) {
    if (!mentions_no_space(store->problem())) return std::nullopt;
    file = store->file();
  } else if (const auto* fs = dynamic_cast<const std::filesystem::filesystem_error*>(&e)) {
    if (fs->code() != std::errc::no_space_on_device && !mentions_no_space(fs->what()))
      return std::nullopt;
    file = fs->path1();
  } else {
    return std::nullopt;
  }
  std::string line = "No space left on device while writing " + file.string();
  const std::optional<std::filesystem::path> dir = experiment_directory_of(file);
  std::error_code error;
  if (dir && std::filesystem::exists(*dir / "experiment.h5", error))
    return line + "; nothing stored is lost; free space and run `benthic resume " + dir->string() +
           "`";
  if (dir)
    return line + "; the experiment was not set up yet (" + dir->string() +
           " holds no experiment.h5); free space and run the job again";
  return line + "; free space and run the command again";
}

}  // namespace

CLI::Validator non_negative_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !(value >= 0) ||
            value > 1.7976931348623157e308)
          return "must be a number >= 0, got " + text;
        return "";
      },
      "NUMBER >= 0");
}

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
  bool verbose = false;
  app.add_flag("--verbose", verbose,
               "when a command fails, print the whole error, the HDF5 library's messages "
               "included (a full disk is otherwise reported in one line)");
  app.fallthrough();  // --verbose after the subcommand's arguments too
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
    const std::optional<std::string> no_space = out_of_space_message(e);
    console.err << "benthic: " << (no_space && !verbose ? *no_space : e.what()) << std::endl;
    return exit_failure;
  }
  return 0;
}

int run_cli(int argc, char** argv, std::optional<MPI_Comm> farm) {
  return run_commands(std::vector<std::string>(argv, argv + argc),
                      Console{std::cout, std::cerr, farm});
}

}  // namespace benthic
