#include "jobs/monitor/status_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "io/h5/atomic_file.hpp"
#include "io/h5/provenance.hpp"

namespace benthic {
namespace {

using Json = nlohmann::ordered_json;

template <class T>
Json optional_json(const std::optional<T>& value) {
  return value ? Json(*value) : Json(nullptr);
}

template <class T>
std::optional<T> optional_of(const Json& object, const char* key) {
  if (!object.contains(key) || object[key].is_null()) return std::nullopt;
  return object[key].get<T>();
}

void add_figures(Json& object, const ProgressFigures& f) {
  object["evaluations"] = f.evaluations;
  object["evaluations_per_second"] = f.evaluations_per_second;
  object["elapsed_seconds"] = f.elapsed_seconds;
  object["seconds_left"] = optional_json(f.seconds_left);
}

ProgressFigures figures_of(const Json& object) {
  ProgressFigures f;
  f.evaluations = object.value("evaluations", std::size_t{0});
  f.evaluations_per_second = object.value("evaluations_per_second", 0.0);
  f.elapsed_seconds = object.value("elapsed_seconds", 0.0);
  f.seconds_left = optional_of<double>(object, "seconds_left");
  return f;
}

}  // namespace

ExperimentProgress progress_of_record(const ExperimentRecord& record, const std::string& state) {
  ExperimentProgress progress;
  progress.experiment = record.name;
  progress.state = state;
  progress.generations = record.generations;
  for (const RunEntry& entry : record.runs) {
    RunProgressEntry run;
    run.name = entry.spec.name();
    run.condition = entry.spec.condition;
    run.seed = entry.spec.seed;
    run.status = std::string(enum_name(entry.status));
    run.generations_done = entry.generations_done;
    progress.runs_done += entry.status == RunStatus::finished ? 1 : 0;
    progress.generations_done += entry.generations_done;
    progress.generations_total += record.generations;
    progress.runs.push_back(run);
  }
  return progress;
}

Json status_json(const ExperimentProgress& progress) {
  Json runs = Json::array();
  for (const RunProgressEntry& r : progress.runs) {
    Json run{{"name", r.name},
             {"condition", r.condition},
             {"seed", r.seed},
             {"status", r.status},
             {"generations_done", r.generations_done},
             {"best_so_far", optional_json(r.best_so_far)},
             {"best_generation", optional_json(r.best_generation)}};
    add_figures(run, r.figures);
    runs.push_back(run);
  }
  Json overall{{"generations_done", progress.generations_done},
               {"generations_total", progress.generations_total}};
  add_figures(overall, progress.figures);
  return {{"experiment", progress.experiment},
          {"state", progress.state},
          {"updated", progress.updated.empty() ? h5::utc_now() : progress.updated},
          {"generations", progress.generations},
          {"runs_total", progress.runs.size()},
          {"runs_done", progress.runs_done},
          {"overall", overall},
          {"runs", runs}};
}

void write_status_file(const std::filesystem::path& path, const ExperimentProgress& progress) {
  h5::write_file_atomically(path, status_json(progress).dump(2) + "\n", h5::Durability::process);
}

ExperimentProgress read_status_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string() + " (no status file)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    const Json status = Json::parse(text.str());
    ExperimentProgress progress;
    progress.experiment = status.at("experiment").get<std::string>();
    progress.state = status.at("state").get<std::string>();
    progress.updated = status.value("updated", std::string());
    progress.generations = status.at("generations").get<int>();
    progress.runs_done = status.value("runs_done", std::size_t{0});
    if (status.contains("overall")) {
      const Json& overall = status["overall"];
      progress.generations_done = overall.value("generations_done", 0);
      progress.generations_total = overall.value("generations_total", 0);
      progress.figures = figures_of(overall);
    }
    for (const Json& r : status.at("runs")) {
      RunProgressEntry run;
      run.name = r.at("name").get<std::string>();
      run.condition = r.value("condition", std::string());
      run.seed = r.value("seed", std::uint64_t{0});
      run.status = r.at("status").get<std::string>();
      run.generations_done = r.at("generations_done").get<int>();
      run.best_so_far = optional_of<double>(r, "best_so_far");
      run.best_generation = optional_of<int>(r, "best_generation");
      run.figures = figures_of(r);
      if (!status.contains("overall")) {  // written by benthic 0.2.0
        progress.generations_done += run.generations_done;
        progress.generations_total += progress.generations;
      }
      progress.runs.push_back(run);
    }
    return progress;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + " is not a benthic status file: " + e.what());
  }
}

}  // namespace benthic
