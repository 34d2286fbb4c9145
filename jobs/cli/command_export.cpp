// `benthic export DIR|RUN.h5... --what runs|generations|individuals|archive --format csv|jsonl`:
// stored results as one tidy table (jobs/analysis/export_table.hpp).
#include <CLI/CLI.hpp>
#include <fstream>
#include <map>
#include <memory>

#include "jobs/cli/commands.hpp"
#include "jobs/analysis/export_table.hpp"

namespace benthic {

void add_export_command(CLI::App& app, const Console& console) {
  struct Options {
    std::vector<std::string> inputs;
    ExportOptions export_options;
    std::string out;
    std::vector<std::string> where;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "export", "stored results as one tidy table (CSV or JSON lines) for pandas or R");
  command->footer(
      "Write the results of stored experiments as one long-format table with one header: one "
      "row per run (--what runs: its identity, generations done, final best survival and every "
      "key of its job), per run and generation (generations: the statistics table, the "
      "default), per individual of every generation (individuals: lineage, operator, survival, "
      "novelty, failure, the genome's size and its named descriptor values), or per archive "
      "entry (archive). Every row begins with experiment, directory, run, condition, seed and "
      "the job keys whose values differ between the exported runs (their grouping keys; --keys "
      "adds more). Numbers are written to full precision (the shortest text that reads back to "
      "the same double); descriptor columns are named as in the run files' `names` attributes "
      "(nm0_survival, nm0_max_cells, nm0_lowest_centre; nm1_s<k>_cells, nm1_s<k>_min_y; "
      "nm2_s<k>_r<row>_c<col>; docs/hdf5-schema.md), empty where a run has no such value. "
      "Inputs as for compare: run files, experiment directories, directories of them.\n"
      "Examples:\n"
      "  benthic export results/paper > generations.csv\n"
      "  benthic export results/a results/b --what individuals --out individuals.csv\n"
      "  benthic export results/paper --what archive --format jsonl > archive.jsonl\n"
      "  python3 -c 'import pandas; print(pandas.read_csv(\"generations.csv\"))'");
  command
      ->add_option("INPUTS", o->inputs,
                   "experiment directories, array job directories or run files")
      ->required();
  const std::map<std::string, ExportWhat> whats{{"runs", ExportWhat::runs},
                                                {"generations", ExportWhat::generations},
                                                {"individuals", ExportWhat::individuals},
                                                {"archive", ExportWhat::archive}};
  command
      ->add_option("--what", o->export_options.what,
                   "the table: runs, generations (default), "
                   "individuals or archive")
      ->transform(CLI::CheckedTransformer(whats, CLI::ignore_case));
  const std::map<std::string, ExportFormat> formats{{"csv", ExportFormat::csv},
                                                    {"jsonl", ExportFormat::jsonl}};
  command
      ->add_option("--format", o->export_options.format,
                   "csv (default; RFC 4180) or jsonl (one JSON object per line)")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case));
  command->add_option("--keys", o->export_options.keys, "more job keys as columns")
      ->delimiter(',')
      ->type_name("KEY[,KEY]");
  command
      ->add_option("--where", o->where,
                   "only the runs whose KEY has VALUE (repeatable): --where condition=nm0")
      ->type_name("KEY=VALUE");
  command->add_option("--out", o->out, "write to this file instead of the standard output")
      ->type_name("FILE");
  command->callback([o, console] {
    const std::vector<std::filesystem::path> inputs(o->inputs.begin(), o->inputs.end());
    const std::vector<StoredRun> runs = select_runs(load_stored_runs(inputs), o->where);
    if (o->out.empty()) {
      export_table(runs, o->export_options, console.out);
      return;
    }
    std::ofstream file(o->out);
    if (!file) throw std::runtime_error(o->out + ": cannot write");
    const std::size_t rows = export_table(runs, o->export_options, file);
    if (!file.flush()) throw std::runtime_error(o->out + ": cannot write");
    console.err << "benthic export: wrote " << rows << " rows of " << runs.size() << " runs to "
                << o->out << '\n';
  });
}

}  // namespace benthic
