// `benthic compare DIR|RUN.h5...`: Figure 1 and Table 2 of the paper from stored runs of any
// experiments, grouped by (experiment, condition) or by job keys.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <memory>

#include "jobs/cli/cli_checks.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/analysis/compare.hpp"
#include "jobs/cli/grouping_arguments.hpp"
#include "jobs/cli/shell_quote.hpp"
#include "jobs/cli/shipped_scripts.hpp"

namespace benthic {
namespace {

// "survival-vs-nm0", "mr05-vs-mr075_survival-vs-nm0": for each grouping key whose value varies,
// its values joined by -vs-; safe in a file name.
std::string default_name(const Comparison& c) {
  std::string name;
  const auto& groups = c.grouping.groups;
  for (std::size_t k = 0; k < c.grouping.keys.size(); ++k) {
    std::vector<std::string> values;
    for (const RunGroup& g : groups)
      if (std::find(values.begin(), values.end(), g.values[k].second) == values.end())
        values.push_back(g.values[k].second);
    if (values.size() < 2 && groups.size() > 1) continue;
    std::string part;
    for (const std::string& v : values) part += (part.empty() ? "" : "-vs-") + v;
    name += (name.empty() ? "" : "_") + part;
  }
  std::string safe;
  for (char ch : name)
    safe += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.' || ch == '_')
                ? ch
                : '_';
  if (safe.size() > 80 || safe.empty()) safe = "comparison";
  return safe;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace

void add_compare_command(CLI::App& app, const Console& console) {
  struct Options {
    std::vector<std::string> inputs;
    GroupingArguments grouping;
    int generation = -1;
    bool csv = false;
    bool tests_csv = false;
    std::string plot;
    std::string name;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "compare groups of runs: best survival per generation (Figure 1), pairwise tests (Table 2)");
  command->footer(
      "Compare the runs of any stored experiments. Runs are grouped by (experiment, condition), "
      "each group labelled by its experiment's name (only the condition when one experiment is "
      "given); --label DIR=NAME renames an experiment, --group-by KEY[,KEY] groups by resolved "
      "job keys instead (e.g. evolution.mutation_rate; the pseudo-keys experiment, condition and "
      "seed too). Runs of one group must agree on every key of their jobs but experiment.*, "
      "output.*, evolution.generations and guards.wall_seconds, and with --group-by every run "
      "must agree on every key not grouped by: otherwise compare refuses, naming the keys, unless "
      "--allow-differences. Prints per group and generation the median, first and third quartile "
      "over runs of the best survival (the paper's Figure 1), then, at one generation, every pair "
      "of groups tested (the paper's Table 2): a t-test paired by seed when both groups hold the "
      "same seeds, Welch's unpaired t-test otherwise (the table says which), Mann-Whitney U and "
      "the Vargha-Delaney A12 effect size, p-values Holm-corrected. A test without degrees of "
      "freedom is not printed; a group of fewer than 5 runs is warned about (little power).\n"
      "An input is a run file, an experiment directory, or a directory of experiment "
      "directories (an array job's DIR, holding DIR/task-*).\n"
      "Examples:\n"
      "  benthic compare results/paper\n"
      "  benthic compare results/mr05 results/mr075 --where condition=nm0 --generation 100\n"
      "  benthic compare results/a results/b --label results/a=low --label results/b=high\n"
      "  benthic compare results/a results/b --group-by evolution.mutation_rate,condition\n"
      "  benthic compare results/array --csv > quartiles.csv\n"
      "  benthic compare results/paper --plot figures   # figures/<name>-*.pdf, .svg, .png");
  command
      ->add_option("INPUTS", o->inputs,
                   "experiment directories, array job directories or run files")
      ->required();
  command
      ->add_option("--generation", o->generation,
                   "the generation of the tests (default: the last one every run reached)")
      ->check(non_negative_number())
      ->type_name("G");
  command->add_option("--label", o->grouping.labels, "name the runs read from DIR (an input) NAME")
      ->type_name("DIR=NAME");
  command
      ->add_option("--group-by", o->grouping.group_by,
                   "group by these job keys instead of (experiment, condition)")
      ->delimiter(',')
      ->type_name("KEY[,KEY]");
  command
      ->add_option("--where", o->grouping.where,
                   "only the runs whose KEY has VALUE (repeatable; any key --group-by takes): "
                   "--where condition=nm0")
      ->type_name("KEY=VALUE");
  command->add_flag("--allow-differences,--force", o->grouping.allow_differences,
                    "compare even when runs differ in keys that are not grouped by (warned)");
  auto* csv = command->add_flag("--csv", o->csv,
                                "print one CSV table instead: group, grouping keys, generation, "
                                "runs, q1, median, q3 (numbers to full precision)");
  command
      ->add_flag("--tests-csv", o->tests_csv,
                 "print the pairwise tests as one CSV table instead (one row per pair)")
      ->excludes(csv);
  command
      ->add_option(
          "--plot", o->plot,
          "also write figures (PDF, SVG, PNG), the two CSV tables and the comparison "
          "(JSON) into this directory, named after the comparison; drawn by "
          "jobs/scripts/plot_runs.py (Python with matplotlib and h5py: BENTHIC_PYTHON, else python3)")
      ->type_name("DIR");
  command->add_option("--name", o->name,
                      "the comparison's name in --plot's file names (default: its groups' labels, "
                      "survival-vs-nm0)");
  command->callback([o, console] {
    const GroupingOptions options = o->grouping.options();
    const std::vector<std::filesystem::path> inputs(o->inputs.begin(), o->inputs.end());
    const Comparison comparison = load_comparison(inputs, options);
    // The Markdown report says them itself; a CSV table cannot.
    if (o->csv || o->tests_csv)
      for (const std::string& w : comparison.grouping.warnings)
        console.err << "benthic compare: warning: " << w << '\n';
    if (o->csv)
      console.out << quartiles_csv(comparison);
    else if (o->tests_csv)
      console.out << tests_csv(comparison, o->generation);
    else
      console.out << format_report(comparison, o->generation);
    if (!o->plot.empty()) {
      const std::filesystem::path dir(o->plot);
      std::filesystem::create_directories(dir);
      const std::string name = o->name.empty() ? default_name(comparison) : o->name;
      const std::filesystem::path prefix = dir / name;
      write_text(prefix.string() + ".json",
                 comparison_json(comparison, o->generation).dump(2) + "\n");
      write_text(prefix.string() + "-quartiles.csv", quartiles_csv(comparison));
      write_text(prefix.string() + "-tests.csv", tests_csv(comparison, o->generation));
      const std::string command_line = python_script_command("plot_runs.py") + " --comparison " +
                                       shell_quoted(prefix.string() + ".json") + " --out " +
                                       shell_quoted(prefix.string());
      if (std::system(command_line.c_str()) != 0)
        throw std::runtime_error("the plot script failed: " + command_line);
    }
  });
}

}  // namespace benthic
