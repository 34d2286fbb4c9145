// `benthic info FILE.h5|DIR [--json]`: what an experiment directory or a stored file holds —
// runs, generations done, best survival so far, archive sizes, status — read through the same
// checked readers as resume, so that a damaged, foreign or non-HDF5 file is reported by name
// with what is wrong, never silently read.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "io/h5/file.hpp"
#include "io/job/job_file.hpp"
#include "io/store/checkpoint.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/isolated_read.hpp"
#include "io/store/run_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/monitor/progress_table.hpp"

namespace benthic {
namespace {

using Json = nlohmann::ordered_json;

struct InfoArguments {
  std::vector<std::string> paths;
  bool json = false;
};

Json provenance_json(const h5::Provenance& p) {
  return {{"program_version", p.program_version},
          {"host", p.host},
          {"ranks", p.ranks},
          {"created", p.created}};
}

// The summary of a run file: generations done, best survival so far and when, the archive.
Json run_json(const std::filesystem::path& path) {
  const RunFile file = RunFile::open(path, h5::Access::read_only);
  const RunFileHeader header = file.header();
  const std::vector<StatisticsRow> rows = file.statistics();
  Json run{{"kind", "run"},
           {"file", path.string()},
           {"experiment", header.experiment},
           {"run", header.spec.name()},
           {"index", header.spec.index},
           {"condition", header.spec.condition},
           {"seed", header.spec.seed},
           {"generations_done", rows.size()},
           {"descriptor_dimension", header.descriptor_dimension}};
  const JobParams job = job_from_json(header.job_json, path.string() + " (its job)");
  run["generations"] = job.evo.evolution.generations;
  run["population"] = job.evo.evolution.population;
  Json best = nullptr;
  Json statistics = Json::array();
  for (const StatisticsRow& row : rows) {
    const GenerationStats& s = row.stats;
    if (best.is_null() || s.best > best["survival"].get<double>())
      best = {{"survival", s.best}, {"generation", s.generation}};
    statistics.push_back({{"generation", s.generation},
                          {"best", s.best},
                          {"q1", s.q1},
                          {"median", s.median},
                          {"q3", s.q3},
                          {"mean", s.mean},
                          {"archive_size", s.archive_size},
                          {"evaluated", s.evaluated},
                          {"failed", s.failed},
                          {"wall_seconds", row.wall_seconds}});
  }
  run["best"] = best;
  run["archive_size"] = rows.empty() ? 0 : rows.back().stats.archive_size;
  run["provenance"] = provenance_json(header.provenance);
  run["statistics"] = statistics;
  return run;
}

Json experiment_json(const std::filesystem::path& directory) {
  const std::filesystem::path path = directory / "experiment.h5";
  ExperimentRecord record;
  try {
    record = read_experiment_file(path);
  } catch (const StoreError& e) {
    throw StoreError(path, e.object(),
                     e.problem() + "; `benthic resume " + directory.string() +
                         "` makes it again from the run files");
  }
  const JobParams job = job_from_json(record.job_json, path.string() + " (its job)");
  Json info{{"kind", "experiment"},
            {"file", path.string()},
            {"experiment", record.name},
            {"preset", std::string(enum_name(job.preset))},
            {"conditions", job.experiment.conditions},
            {"seeds",
             {job.experiment.first_seed,
              job.experiment.first_seed + job.experiment.runs_per_condition - 1}},
            {"population", job.evo.evolution.population},
            {"generations", record.generations},
            {"provenance", provenance_json(record.provenance)}};
  Json runs = Json::array();
  std::size_t finished = 0;
  bool damaged = false;
  for (const RunEntry& entry : record.runs) {
    Json run{{"run", entry.spec.name()},
             {"condition", entry.spec.condition},
             {"seed", entry.spec.seed},
             {"status", std::string(enum_name(entry.status))},
             {"file", entry.file}};
    finished += entry.status == RunStatus::finished ? 1 : 0;
    // While a generation is appended the run file is inconsistent for a moment: read the copy
    // that is whole.
    const MirroredRunFile copies(directory / entry.file);
    try {
      // The run file must be the run experiment.h5 lists (a copied-over file is not).
      const std::string mismatch = run_identity_mismatch(
          RunFile::open(copies.readable_copy(), h5::Access::read_only).header(), entry.spec,
          record.name, record.job_json);
      if (!mismatch.empty())
        throw StoreError(directory / entry.file, "",
                         mismatch +
                             "; put the run's own file back, or delete it and `benthic "
                             "resume` does the run again");
      const Json stored = run_json(copies.readable_copy());
      run["generations_done"] = stored["generations_done"];
      run["best"] = stored["best"];
      run["archive_size"] = stored["archive_size"];
      // The checkpoint resume would continue from, read as resume reads it; a newer one that
      // is damaged is a problem (resume would fall back, losing generations).
      const CheckpointSearch search = find_newest_checkpoint(
          directory / "checkpoints" / entry.spec.name(), stored["generations_done"].get<int>());
      run["resume_from"] = search.checkpoint
                               ? Json{{"file", search.path.string()},
                                      {"generation", search.checkpoint->state.generation}}
                               : Json(nullptr);
      run["checkpoint_problems"] = search.warnings;
      if (!search.warnings.empty()) damaged = true;
    } catch (const std::exception& e) {
      std::string error = e.what();
      // A kill in the middle of an append damages at most one of the two copies.
      if (std::filesystem::exists(copies.mirror()))
        error += " (`benthic resume` restores it from its mirror)";
      run["error"] = error;
      damaged = true;
    }
    runs.push_back(run);
  }
  info["runs_finished"] = finished;
  info["runs"] = runs;
  info["damaged"] = damaged;
  return info;
}

Json checkpoint_json(const std::filesystem::path& path) {
  const Checkpoint c = read_checkpoint(path);
  std::size_t evaluated = 0;
  for (const Individual& ind : c.state.population) evaluated += ind.result_source != kNoGenome;
  return {{"kind", "checkpoint"},
          {"file", path.string()},
          {"run", c.spec.name()},
          {"generation", c.state.generation},
          {"population", c.state.population.size()},
          {"evaluated", evaluated},
          {"archive_size", c.state.archive.size()},
          {"next_id", value_of(c.state.next_id)},
          {"checksum", "valid"},
          {"program_version", c.program_version}};
}

Json trajectory_json(const std::filesystem::path& path) {
  const Trajectory t = read_trajectory(path);
  std::size_t most = 0;
  for (const TrajectoryFrame& f : t.frames) most = std::max(most, f.id.size());
  return {{"kind", "trajectory"},
          {"file", path.string()},
          {"xdmf", xdmf_path(path).string()},
          {"run", t.info.run},
          {"generation", t.info.generation},
          {"genome_id", value_of(t.info.genome)},
          {"survival", t.info.survival},
          {"frames", t.frames.size()},
          {"frame_interval", t.interval},
          {"last_step", t.frames.empty() ? 0 : t.frames.back().step},
          {"most_cells", most}};
}

Json info_of(const std::filesystem::path& path) {
  if (std::filesystem::is_directory(path)) {
    if (!std::filesystem::exists(path / "experiment.h5"))
      throw StoreError(path, "", "holds no experiment (no experiment.h5)");
    return experiment_json(path);
  }
  // Which kind of file it is, asked in a reading child (io/store/isolated_read.hpp) as every read
  // of a user's file: a damaged file may crash the HDF5 library already there. No schema
  // attribute: an empty list.
  const std::vector<std::string> schemas = read_isolated<std::vector<std::string>>(path, [&] {
    const std::optional<std::string> found =
        h5::schema_of(h5::File::open(path, h5::Access::read_only));
    return found ? std::vector<std::string>{*found} : std::vector<std::string>{};
  });
  const std::optional<std::string> schema =
      schemas.empty() ? std::nullopt : std::optional<std::string>(schemas.front());
  if (!schema)
    throw StoreError(path, "", "an HDF5 file, but not one of benthic's (no 'schema' attribute)");
  if (*schema == kExperimentSchema) {
    // An experiment is its directory: the file is only read as DIR/experiment.h5.
    if (path.filename() != "experiment.h5")
      throw StoreError(path, "",
                       "an experiment file, named otherwise than experiment.h5: info reads an "
                       "experiment from its directory; give the directory that holds it as "
                       "experiment.h5");
    return experiment_json(path.parent_path());
  }
  if (*schema == kRunSchema) return run_json(path);
  if (*schema == kCheckpointSchema) return checkpoint_json(path);
  if (*schema == kTrajectorySchema) return trajectory_json(path);
  throw StoreError(path, "", "an HDF5 file of unknown schema '" + *schema + "'");
}

std::string number(const Json& value, const char* format) {
  if (value.is_null()) return "-";
  char text[64];
  std::snprintf(text, sizeof text, format, value.get<double>());
  return text;
}

std::string best_text(const Json& best) {
  if (best.is_null()) return "-";
  return number(best["survival"], "%.3f") + " (gen " +
         std::to_string(best["generation"].get<int>()) + ")";
}

void print_experiment(std::ostream& out, const Json& info) {
  const Json& p = info["provenance"];
  out << "experiment " << info["experiment"].get<std::string>() << " ("
      << info["file"].get<std::string>() << ")\n"
      << "  made by benthic " << p["program_version"].get<std::string>() << " on "
      << p["host"].get<std::string>() << ", " << p["ranks"].get<int>() << " rank(s), "
      << p["created"].get<std::string>() << "\n"
      << "  job: " << info["preset"].get<std::string>() << " preset, conditions "
      << info["conditions"].dump() << ", seeds " << info["seeds"][0].get<std::int64_t>() << ".."
      << info["seeds"][1].get<std::int64_t>() << ", population " << info["population"].get<int>()
      << ", " << info["generations"].get<int>() << " generations\n"
      << "  runs finished: " << info["runs_finished"].get<std::size_t>() << " of "
      << info["runs"].size() << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-16s %-9s %-10s %11s  %-22s %7s\n", "run", "condition",
                "status", "generations", "best survival", "archive");
  out << line;
  const int generations = info["generations"].get<int>();
  for (const Json& run : info["runs"]) {
    if (run.contains("error")) {
      std::snprintf(line, sizeof line, "  %-16s %-9s %-10s ", run["run"].get<std::string>().c_str(),
                    run["condition"].get<std::string>().c_str(),
                    run["status"].get<std::string>().c_str());
      out << line << "DAMAGED: " << run["error"].get<std::string>() << "\n";
      continue;
    }
    const std::string done =
        std::to_string(run["generations_done"].get<int>()) + "/" + std::to_string(generations);
    std::snprintf(line, sizeof line, "  %-16s %-9s %-10s %11s  %-22s %7zu\n",
                  run["run"].get<std::string>().c_str(),
                  run["condition"].get<std::string>().c_str(),
                  run["status"].get<std::string>().c_str(), done.c_str(),
                  best_text(run["best"]).c_str(), run["archive_size"].get<std::size_t>());
    out << line;
    const std::string indent(2 + 16 + 1, ' ');
    if (run.contains("resume_from")) {
      const Json& from = run["resume_from"];
      out << indent << "resume continues from "
          << (from.is_null() ? std::string("generation 0 (no usable checkpoint)")
                             : from["file"].get<std::string>() + " (generation " +
                                   std::to_string(from["generation"].get<int>()) + ")")
          << "\n";
      for (const Json& problem : run["checkpoint_problems"])
        out << indent << "DAMAGED checkpoint: " << problem.get<std::string>() << "\n";
    }
  }
}

void print_run(std::ostream& out, const Json& info) {
  out << "run " << info["run"].get<std::string>() << " of experiment "
      << info["experiment"].get<std::string>() << " (" << info["file"].get<std::string>() << ")\n"
      << "  condition " << info["condition"].get<std::string>() << ", seed "
      << info["seed"].get<std::uint64_t>() << ", population " << info["population"].get<int>()
      << ", descriptor of " << info["descriptor_dimension"].get<std::size_t>() << " values\n"
      << "  generations done: " << info["generations_done"].get<std::size_t>() << " of "
      << info["generations"].get<int>() << "; best survival so far " << best_text(info["best"])
      << "; archive " << info["archive_size"].get<std::size_t>() << " entries\n";
  const Json& rows = info["statistics"];
  constexpr std::size_t shown = 20;  // the last generations; --json gives them all
  if (rows.empty()) return;
  if (rows.size() > shown) out << "  (the last " << shown << " generations; --json lists all)\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %5s %10s %10s %10s %10s %8s %7s\n", "gen", "best", "q1",
                "median", "q3", "archive", "failed");
  out << line;
  for (std::size_t i = rows.size() > shown ? rows.size() - shown : 0; i < rows.size(); ++i) {
    const Json& r = rows[i];
    std::snprintf(line, sizeof line, "  %5d %10.3f %10.3f %10.3f %10.3f %8zu %7zu\n",
                  r["generation"].get<int>(), r["best"].get<double>(), r["q1"].get<double>(),
                  r["median"].get<double>(), r["q3"].get<double>(),
                  r["archive_size"].get<std::size_t>(), r["failed"].get<std::size_t>());
    out << line;
  }
}

void print_other(std::ostream& out, const Json& info) {
  out << info["kind"].get<std::string>() << " " << info["file"].get<std::string>() << "\n";
  for (const auto& [key, value] : info.items())
    if (key != "kind" && key != "file")
      out << "  " << key << ": " << (value.is_string() ? value.get<std::string>() : value.dump())
          << "\n";
}

// A file, or a directory that holds an experiment itself (not a directory of them).
bool is_experiment_or_file(const std::filesystem::path& path) {
  return !std::filesystem::is_directory(path) || std::filesystem::exists(path / "experiment.h5");
}

// The progress of many experiment directories as one table (or JSON: one object per directory,
// as its status.json holds it).
void print_progress_table(const Console& console, const std::vector<std::string>& paths,
                          bool json) {
  std::vector<DirectoryProgress> directories;
  for (const std::filesystem::path& dir : experiment_directories({paths.begin(), paths.end()}))
    directories.push_back(read_directory_progress(dir));
  if (!json) {
    console.out << progress_table(directories) << std::flush;
    return;
  }
  Json all = Json::array();
  for (const DirectoryProgress& d : directories) {
    Json status{{"directory", d.directory.string()}};
    const Json stored = status_json(d.progress);
    for (const auto& [key, value] : stored.items()) status[key] = value;
    all.push_back(status);
  }
  console.out << all.dump(2) << std::endl;
}

}  // namespace

void add_info_command(CLI::App& app, const Console& console) {
  auto args = std::make_shared<InfoArguments>();
  CLI::App* command = app.add_subcommand(
      "info", "summarise an experiment directory or a stored file (--json for scripts)");
  command->footer(
      "Show what an experiment directory or a stored file holds: for an experiment its job, and "
      "per run the status, generations done, best survival so far and archive size; for a run file "
      "its statistics per generation; for a checkpoint or a trajectory what it is of.\n\n"
      "Every file is read through the same checks as `benthic resume`: a damaged, truncated or "
      "foreign file (or one that is not HDF5) is reported by name with what is wrong, and the "
      "exit status is 1.\n\n"
      "Several experiment directories (an array job's DIR/task-*), or a directory of them, "
      "give one table instead: a row per run with its status, generations, best survival so "
      "far, evaluations per second, elapsed and time left, as each directory's status.json "
      "holds them, and a line per directory and for all together. A directory whose job died "
      "without closing it shows `killed`. `benthic watch` refreshes that table.");
  command
      ->add_option("PATH", args->paths,
                   "an experiment directory, or a benthic .h5 file; several directories (or a "
                   "directory of experiment directories) give one progress table")
      ->required();
  command->add_flag("--json", args->json, "print the same as JSON");
  command->callback([args, console] {
    if (args->paths.size() > 1 || !is_experiment_or_file(args->paths.front())) {
      print_progress_table(console, args->paths, args->json);
      return;
    }
    const std::string& path = args->paths.front();
    const Json info = info_of(path);
    if (args->json) {
      console.out << info.dump(2) << std::endl;
    } else if (info["kind"] == "experiment") {
      print_experiment(console.out, info);
    } else if (info["kind"] == "run") {
      print_run(console.out, info);
    } else {
      print_other(console.out, info);
    }
    if (info.value("damaged", false))
      throw std::runtime_error(path + ": some run files or checkpoints are damaged (see above)");
  });
}

}  // namespace benthic
