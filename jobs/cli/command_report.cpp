// `benthic report DIR|RUN.h5... --out report.html`: one self-contained static page (no server, no
// network: every figure inlined as a data URI) with the experiments' jobs, the comparison's tables
// and figures, and the best organism of each group with its lineage. The C++ side gathers
// everything into a work directory (compare's figures and tables, lineage tables and figures,
// organism pictures) and a manifest; jobs/scripts/make_report.py writes the page from the manifest.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "io/genome/genome_file.hpp"
#include "io/job/job_file.hpp"
#include "io/store/run_file.hpp"
#include "jobs/analysis/compare.hpp"
#include "jobs/analysis/lineage.hpp"
#include "jobs/analysis/stored_genome.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/cli/grouping_arguments.hpp"
#include "jobs/cli/shell_quote.hpp"
#include "jobs/cli/shipped_scripts.hpp"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out.flush()) throw std::runtime_error(path.string() + ": cannot write");
}

std::string shell_quoted(const fs::path& path) {
  return benthic::shell_quoted(path.string());  // the string overload, not this one
}

void run_or_throw(const std::string& command) {
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
}

// "wrote PATH" lines of a script's output.
std::vector<std::string> written_by(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot start: " + command);
  std::vector<std::string> files;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) {
    std::string line(buffer);
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    if (line.rfind("wrote ", 0) == 0) files.push_back(line.substr(6));
  }
  if (pclose(pipe.release()) != 0) throw std::runtime_error("failed: " + command);
  return files;
}

std::string safe_name(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out;
}

// The best individual of a group at its runs' last stored generation (the first run in the
// group's order on ties), with its lineage and pictures of the organism.
Json best_organism(const Comparison& c, const RunGroup& group, const fs::path& work,
                   const Console& console) {
  const StoredRun* best_run = nullptr;
  StoredGenome best;
  for (std::size_t i : group.members) {
    const StoredRun& r = c.runs[i];
    if (r.generations_done == 0) continue;
    StoredGenome candidate = choose_stored_genome(r.file.string(), -1, "best");
    if (!best_run || candidate.individual.evaluation.survival > best.individual.evaluation.survival)
      best_run = &r, best = std::move(candidate);
  }
  if (!best_run) return nullptr;
  const std::string name = safe_name(group.label);
  const std::uint64_t id = value_of(best.individual.id);
  Json j;
  j["group"] = group.label;
  j["run"] = best_run->name();
  j["file"] = best_run->file.string();
  j["generation"] = best.generation;
  j["id"] = id;
  j["survival"] = best.individual.evaluation.survival;
  j["descriptor"] = best.individual.evaluation.descriptor;
  j["operator"] = std::string(enum_name(best.individual.made_by));
  j["genome"] = nlohmann::json::parse(genome_to_json(best.individual.genome));

  // Lineage: table and figure.
  const Genealogy genealogy = read_genealogy(best_run->file.string());
  const auto line = ancestry(genealogy, id);
  const fs::path lineage_csv = work / ("lineage-" + name + ".csv");
  {
    std::ofstream out(lineage_csv);
    write_ancestry_csv(out, line);
  }
  j["lineage_csv"] = lineage_csv.string();
  j["lineage_figures"] = written_by(python_script_command("plot_lineage.py") + " " +
                                    shell_quoted(best_run->file) + " " + shell_quoted(lineage_csv) +
                                    " --out " + shell_quoted(work / ("lineage-" + name)));

  // The organism: the run's own trajectory of that generation when it stored one, else a replay.
  fs::path trajectory;
  if (!best_run->experiment_directory.empty()) {
    char file[32];
    std::snprintf(file, sizeof file, "gen-%05d.h5", best.generation);
    trajectory = best_run->experiment_directory / "trajectories" / best_run->name() / file;
  }
  if (trajectory.empty() || !fs::exists(trajectory)) {
    trajectory = work / ("organism-" + name + ".h5");
    // This program itself (read here: in the shell, /proc/self/exe would be the shell).
    const fs::path self = fs::read_symlink("/proc/self/exe");
    const std::string replay = shell_quoted(self) + " replay " + shell_quoted(best_run->file) +
                               " --generation " + std::to_string(best.generation) + " --genome " +
                               std::to_string(id) + " --out " + shell_quoted(trajectory) +
                               " > /dev/null";
    console.err << "benthic report: replaying genome " << id << " of " << best_run->name()
                << " for its pictures\n";
    run_or_throw(replay);
  }
  j["trajectory"] = trajectory.string();
  j["pictures_directory"] = (work / ("organism-" + name)).string();
  return j;
}

}  // namespace

void add_report_command(CLI::App& app, const Console& console) {
  struct Options {
    std::vector<std::string> inputs;
    GroupingArguments grouping;
    std::string out;
    std::string files;
    std::string title;
    int generation = -1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "report", "one self-contained HTML page of experiments: jobs, comparison, figures, best");
  command->footer(
      "Write one static HTML page, readable offline by anyone (every figure is inlined as a "
      "data URI; no script fetches anything): the inputs and each experiment's job, the groups "
      "and the comparison's tables (as `benthic compare`, with the same grouping options), "
      "every figure of `compare --plot` (survival over generations, final generation, archive, "
      "descriptor space), and for each group its best organism at the last generation (run, "
      "id, survival, descriptor, the genome as JSON), pictures of it (side and top views at "
      "four times) and its lineage (table and figure). Made with jobs/scripts/plot_runs.py, "
      "plot_lineage.py, draw_organism.py and make_report.py (run by $BENTHIC_PYTHON, else the "
      "first python3 on PATH with matplotlib and h5py, else /usr/bin/python3).\n"
      "Examples:\n"
      "  benthic report results/paper --out paper.html\n"
      "  benthic report results/mr05 results/mr075 --out mutation.html --title 'Mutation rate'");
  command
      ->add_option("INPUTS", o->inputs,
                   "experiment directories, array job directories or run files")
      ->required();
  command->add_option("--out", o->out, "the page to write")->required()->type_name("FILE.html");
  command->add_option("--title", o->title, "the page's title (default: the experiments' names)");
  command
      ->add_option("--files", o->files,
                   "keep the figures, tables and manifest the page is made of in this "
                   "directory (default: a temporary one, removed)")
      ->type_name("DIR");
  command->add_option("--generation", o->generation, "the generation of the tests");
  command->add_option("--label", o->grouping.labels, "as for compare")->type_name("DIR=NAME");
  command->add_option("--group-by", o->grouping.group_by, "as for compare")
      ->delimiter(',')
      ->type_name("KEY[,KEY]");
  command->add_option("--where", o->grouping.where, "as for compare")->type_name("KEY=VALUE");
  command->add_flag("--allow-differences", o->grouping.allow_differences, "as for compare");
  command->callback([o, console] {
    const GroupingOptions options = o->grouping.options();
    const std::vector<fs::path> inputs(o->inputs.begin(), o->inputs.end());
    const Comparison c = load_comparison(inputs, options);

    const bool temporary = o->files.empty();
    const fs::path work =
        temporary ? fs::temp_directory_path() / ("benthic-report-" + std::to_string(getpid()))
                  : fs::path(o->files);
    fs::create_directories(work);
    struct Cleanup {
      fs::path path;
      ~Cleanup() {
        std::error_code e;
        if (!path.empty()) fs::remove_all(path, e);
      }
    } cleanup{temporary ? work : fs::path()};

    Json manifest;
    std::vector<std::string> names;
    for (const StoredRun& r : c.runs)
      if (std::find(names.begin(), names.end(), r.experiment) == names.end())
        names.push_back(r.experiment);
    std::string title = o->title;
    if (title.empty())
      for (const std::string& n : names) title += (title.empty() ? "" : ", ") + n;
    manifest["title"] = title;
    manifest["program_version"] = BENTHIC_VERSION;
    manifest["inputs"] = o->inputs;
    manifest["experiments"] = Json::array();
    std::vector<fs::path> seen;
    for (const StoredRun& r : c.runs) {
      const fs::path where = r.experiment_directory.empty() ? r.file : r.experiment_directory;
      if (std::find(seen.begin(), seen.end(), where) != seen.end()) continue;
      seen.push_back(where);
      std::size_t runs = 0;
      for (const StoredRun& other : c.runs)
        runs +=
            (other.experiment_directory.empty() ? other.file : other.experiment_directory) == where;
      manifest["experiments"].push_back(
          {{"directory", where.string()},
           {"name", r.experiment},
           {"runs", runs},
           {"job_toml", job_to_toml(job_from_json(r.job_json, r.file.string()))}});
    }
    const Json comparison = comparison_json(c, o->generation);
    manifest["comparison"] = comparison;
    manifest["report_markdown"] = format_report(c, o->generation);
    const fs::path prefix = work / "comparison";
    write_text(work / "comparison.json", comparison.dump(2));
    write_text(prefix.string() + "-quartiles.csv", quartiles_csv(c));
    write_text(prefix.string() + "-tests.csv", tests_csv(c, o->generation));
    manifest["quartiles_csv"] = prefix.string() + "-quartiles.csv";
    manifest["tests_csv"] = prefix.string() + "-tests.csv";
    manifest["figures"] =
        written_by(python_script_command("plot_runs.py") + " --comparison " +
                   shell_quoted(work / "comparison.json") + " --out " + shell_quoted(prefix));
    manifest["best"] = Json::array();
    for (const RunGroup& g : c.grouping.groups) {
      Json best = best_organism(c, g, work, console);
      if (!best.is_null()) manifest["best"].push_back(best);
    }
    // Pictures of every best organism on common axes (each fitted to all their trajectories).
    std::string all_trajectories;
    for (const Json& best : manifest["best"])
      all_trajectories += " " + shell_quoted(best["trajectory"].get<std::string>());
    for (Json& best : manifest["best"])
      best["pictures"] = written_by(
          python_script_command("draw_organism.py") + " " +
          shell_quoted(best["trajectory"].get<std::string>()) + " --out " +
          shell_quoted(best["pictures_directory"].get<std::string>()) + " --colour place" +
          (all_trajectories.empty() ? "" : " --extent-of" + all_trajectories));
    write_text(work / "report.json", manifest.dump(2));
    run_or_throw(python_script_command("make_report.py") + " " +
                 shell_quoted(work / "report.json") + " --out " + shell_quoted(o->out) +
                 " > /dev/null");
    console.out << "benthic report: wrote " << o->out << " (" << c.runs.size() << " runs, "
                << c.grouping.groups.size() << " groups)\n";
  });
}

}  // namespace benthic
