// `benthic lineage RUN.h5 [--generation G] [--id ID|best] [--csv] [--plot DIR] [--graphml FILE]
// [--newick FILE]`: the ancestry of a stored genome and the run's genealogy (jobs/analysis/lineage.hpp).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "jobs/cli/commands.hpp"
#include "jobs/analysis/lineage.hpp"
#include "jobs/cli/shell_quote.hpp"
#include "jobs/cli/shipped_scripts.hpp"
#include "jobs/analysis/stored_genome.hpp"

namespace benthic {

void add_lineage_command(CLI::App& app, const Console& console) {
  struct Options {
    std::string run_file;
    int generation = -1;
    std::string id = "best";
    bool csv = false;
    std::string plot, graphml, newick;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("lineage", "the ancestry of a stored genome, and the run's genealogy");
  command->footer(
      "Print the ancestry of one genome of a run file (default: the best of the last generation "
      "stored, as `benthic replay` and `benthic genome` choose): the line of first parents back "
      "to generation 0, one row per ancestor with its generation, id, the operator that made it "
      "(initial, copy, mutation, crossover, crossover+mutation, elite; `reused` when its results "
      "were copied from an identical parent), its parents (a crossover has a second one), "
      "survival, largest number of cells (Nm0's, when the run stores Nm0) and novelty. --plot "
      "draws survival along the lineage with each operator marked, beside the run's best and "
      "median survival per generation (jobs/scripts/plot_lineage.py; PDF, SVG, PNG). --graphml writes "
      "the whole run's genealogy (every individual, an edge from each parent, crossovers "
      "included); --newick the tree of first parents (each node g<id>_gen<generation>).\n"
      "Examples:\n"
      "  benthic lineage results/paper/runs/nm0-1.h5\n"
      "  benthic lineage results/paper/runs/nm0-1.h5 --generation 50 --id 10077 --csv\n"
      "  benthic lineage results/paper/runs/nm0-1.h5 --plot figures --graphml nm0-1.graphml");
  command->add_option("RUN", o->run_file, "the run file, e.g. results/quick/runs/nm0-1.h5")
      ->required();
  command->add_option("--generation", o->generation, "the genome's generation (default: the last)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("G");
  command->add_option("--id,--genome", o->id, "`best` (default) or a genome id of that generation")
      ->type_name("ID|best");
  command->add_flag("--csv", o->csv, "print the ancestry as CSV (full precision) instead");
  command->add_option("--plot", o->plot, "draw the lineage into this directory")->type_name("DIR");
  command->add_option("--graphml", o->graphml, "write the run's genealogy as GraphML")
      ->type_name("FILE");
  command->add_option("--newick", o->newick, "write the tree of first parents as Newick")
      ->type_name("FILE");
  command->callback([o, console] {
    const StoredGenome chosen = choose_stored_genome(o->run_file, o->generation, o->id);
    const Genealogy genealogy = read_genealogy(o->run_file);
    const auto line = ancestry(genealogy, value_of(chosen.individual.id));
    if (o->csv) {
      write_ancestry_csv(console.out, line);
    } else {
      console.out << "lineage of genome " << value_of(chosen.individual.id) << " of generation "
                  << chosen.generation << " of run " << genealogy.run << " (" << o->run_file << ")"
                  << (chosen.best ? ", the best" : "") << ": " << line.size()
                  << " ancestors through first parents\n";
      write_ancestry_table(console.out, line);
    }
    auto write = [](const std::string& path, auto&& writer) {
      std::ofstream file(path);
      writer(file);
      if (!file.flush()) throw std::runtime_error(path + ": cannot write");
    };
    if (!o->graphml.empty())
      write(o->graphml, [&](std::ostream& out) { write_graphml(out, genealogy); });
    if (!o->newick.empty())
      write(o->newick, [&](std::ostream& out) { write_newick(out, genealogy); });
    if (!o->plot.empty()) {
      std::filesystem::create_directories(o->plot);
      const std::string prefix =
          (std::filesystem::path(o->plot) /
           (genealogy.run + "-lineage-" + std::to_string(value_of(chosen.individual.id))))
              .string();
      write(prefix + ".csv", [&](std::ostream& out) { write_ancestry_csv(out, line); });
      const std::string command_line =
          python_script_command("plot_lineage.py") + " " + shell_quoted(o->run_file) + " " +
          shell_quoted(prefix + ".csv") + " --out " + shell_quoted(prefix) + " >&2";
      if (std::system(command_line.c_str()) != 0)
        throw std::runtime_error("the plot script failed: " + command_line);
    }
  });
}

}  // namespace benthic
