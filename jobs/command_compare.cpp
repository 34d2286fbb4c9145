// `benthic compare DIR|RUN.h5...`: Figure 1 and Table 2 of the paper from stored runs.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <memory>

#include "jobs/cli_checks.hpp"
#include "jobs/commands.hpp"
#include "jobs/compare.hpp"

namespace benthic {

void add_compare_command(CLI::App& app, const Console& console) {
  struct Options {
    std::vector<std::string> inputs;
    int generation = -1;
    bool csv = false;
    bool force = false;
    std::string plot;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "compare conditions: best survival per generation (Figure 1), pairwise tests (Table 2)");
  command->footer(
      "Compare the conditions of stored experiments: per condition and generation the median, "
      "first and third quartile over runs of the best survival (the paper's Figure 1), then, "
      "at one generation, every pair of conditions tested with the paired Student t-test (runs "
      "paired by seed order) and Mann-Whitney U with the Vargha-Delaney A12 effect size, "
      "p-values Holm-corrected (the paper's Table 2). Runs of different jobs can be compared "
      "when their world parameters agree.\n"
      "Examples:\n"
      "  benthic compare results/paper\n"
      "  benthic compare results/paper results/paper-more-seeds --generation 100 --csv\n"
      "  benthic compare results/paper --plot figures/paper   # figures/paper-*.png and .svg");
  command->add_option("INPUTS", o->inputs, "experiment directories (their runs/*.h5) or run files")
      ->required();
  command
      ->add_option("--generation", o->generation,
                   "the generation of the tests (default: the last one every run reached)")
      ->check(non_negative_number())
      ->type_name("G");
  command->add_flag("--csv", o->csv, "print CSV instead of Markdown");
  command->add_flag("--force", o->force, "compare even when the runs' world parameters differ");
  command->add_option("--plot", o->plot,
                      "also draw the plots (PNG and SVG) with this path prefix, using "
                      "jobs/plot_runs.py and Debian's /usr/bin/python3 (matplotlib, h5py)");
  command->callback([o, console] {
    std::vector<std::filesystem::path> inputs(o->inputs.begin(), o->inputs.end());
    const std::vector<RunCurve> runs = load_run_curves(inputs);
    const std::vector<std::string> differing = differing_world_keys(runs);
    if (!differing.empty()) {
      std::string keys;
      for (const auto& k : differing) keys += (keys.empty() ? "" : ", ") + k;
      if (!o->force)
        throw std::runtime_error("the runs' world parameters differ (" + keys +
                                 "): their survival times are not comparable; use --force to "
                                 "compare anyway");
      console.err << "benthic compare: warning: world parameters differ: " << keys << '\n';
    }
    console.out << format_report(runs, o->generation, o->csv);
    if (!o->plot.empty()) {
      std::string command_line =
          "/usr/bin/python3 '" BENTHIC_SCRIPTS_DIR "/plot_runs.py' --out '" + o->plot + "'";
      for (const auto& i : o->inputs) command_line += " '" + i + "'";
      if (std::system(command_line.c_str()) != 0)
        throw std::runtime_error("the plot script failed: " + command_line);
    }
  });
}

}  // namespace benthic
