#include "jobs/analysis/stored_runs.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "io/store/experiment_file.hpp"
#include "io/job/job_file.hpp"
#include "io/job/key_suggest.hpp"
#include "io/store/model_revision_check.hpp"
#include "io/store/run_file.hpp"
#include "io/h5/store_error.hpp"

namespace benthic {
namespace {

namespace fs = std::filesystem;

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  } else if (j.is_string()) {
    out[prefix] = j.get<std::string>();
  } else if (j.is_number_float()) {
    out[prefix] = exact_number(j.get<double>());
  } else {
    out[prefix] = j.dump();
  }
}

std::vector<fs::path> run_files_in(const fs::path& runs) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(runs))
    if (entry.path().extension() == ".h5") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The experiment directories under `input` that hold runs/ (input itself, or its
// subdirectories: an array job's task-*).
std::vector<fs::path> experiment_directories(const fs::path& input) {
  if (fs::is_directory(input / "runs")) return {input};
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(input))
    if (entry.is_directory() && fs::is_directory(entry.path() / "runs"))
      found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

std::string exact_number(double value) {
  char text[64];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  return error == std::errc() ? std::string(text, end) : std::string("nan");
}

std::vector<fs::path> expand_run_inputs(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> files;
  for (const fs::path& input : inputs) {
    if (!fs::exists(input))
      throw std::runtime_error(input.string() + ": no such file or directory");
    if (!fs::is_directory(input)) {
      files.push_back(input);
      continue;
    }
    const std::vector<fs::path> directories = experiment_directories(input);
    if (directories.empty())
      throw std::runtime_error(input.string() +
                               ": not an experiment directory (no runs/ folder in it or in its "
                               "subdirectories)");
    for (const fs::path& directory : directories) {
      const std::vector<fs::path> found = run_files_in(directory / "runs");
      if (found.empty())
        throw std::runtime_error((directory / "runs").string() + ": holds no run file");
      files.insert(files.end(), found.begin(), found.end());
    }
  }
  return files;
}

namespace {

// In an experiment directory, each run file must be the run experiment.h5 lists under its name,
// and every run it lists must have its file: a run file copied over another's is never read as
// that run (docs/bad-input.md). `records` caches each directory's experiment file.
void check_identity(const fs::path& file, const RunFileHeader& header,
                    std::map<fs::path, std::optional<ExperimentRecord>>& records) {
  if (file.parent_path().filename() != "runs") return;
  const fs::path directory = file.parent_path().parent_path();
  auto [found, inserted] = records.try_emplace(directory);
  if (inserted && fs::exists(directory / "experiment.h5")) {
    found->second = read_experiment_file(directory / "experiment.h5");
    for (const RunEntry& entry : found->second->runs)
      if (!fs::exists(directory / entry.file))
        throw StoreError(directory / entry.file, "",
                         "missing: experiment.h5 lists it for run " + entry.spec.name());
  }
  if (!found->second) return;
  const ExperimentRecord& record = *found->second;
  const std::string name = "runs/" + file.filename().string();
  const auto entry = std::find_if(record.runs.begin(), record.runs.end(),
                                  [&](const RunEntry& e) { return e.file == name; });
  if (entry == record.runs.end())
    throw StoreError(file, "",
                     "is not a run of the experiment (experiment.h5 lists no " + name +
                         "); move it out of " + directory.string());
  const std::string mismatch =
      run_identity_mismatch(header, entry->spec, record.name, record.job_json);
  if (!mismatch.empty()) throw StoreError(file, "", mismatch + "; put the run's own file back");
}

}  // namespace

std::vector<StoredRun> load_stored_runs(const std::vector<fs::path>& inputs) {
  std::map<fs::path, std::optional<ExperimentRecord>> records;
  std::vector<StoredRun> all;
  for (const fs::path& input : inputs) {
    std::vector<StoredRun> of_input;
    for (const fs::path& file : expand_run_inputs({input})) {
      const RunFile run =
          RunFile::open(MirroredRunFile(file).readable_copy(), h5::Access::read_only);
      const RunFileHeader header = run.header();
      check_identity(file, header, records);
      StoredRun r;
      r.file = file;
      r.input = input;
      if (file.parent_path().filename() == "runs")
        r.experiment_directory = file.parent_path().parent_path();
      r.experiment = header.experiment;
      r.condition = header.spec.condition;
      r.seed = header.spec.seed;
      r.index = header.spec.index;
      r.descriptor_dimension = header.descriptor_dimension;
      r.generations_done = run.generations_done();
      r.job_json = header.job_json;
      flatten(nlohmann::json::parse(header.job_json), "", r.keys);
      of_input.push_back(std::move(r));
    }
    // Experiments in the order found, within each the job's order of runs.
    std::vector<fs::path> directories;
    for (const StoredRun& r : of_input)
      if (std::find(directories.begin(), directories.end(), r.experiment_directory) ==
          directories.end())
        directories.push_back(r.experiment_directory);
    auto position = [&](const StoredRun& r) {
      return std::find(directories.begin(), directories.end(), r.experiment_directory) -
             directories.begin();
    };
    std::stable_sort(of_input.begin(), of_input.end(), [&](const StoredRun& a, const StoredRun& b) {
      const auto pa = position(a), pb = position(b);
      return pa != pb ? pa < pb : a.index < b.index;
    });
    for (StoredRun& r : of_input) all.push_back(std::move(r));
  }
  // Results of different model revisions are never compared (engine/core/model_revision.hpp).
  const auto revision = [](const StoredRun& r) {
    const auto found = r.keys.find(kModelRevisionKey);
    return found == r.keys.end() ? 1 : std::stoi(found->second);  // absent: before revisions
  };
  for (const StoredRun& r : all)
    if (revision(r) != revision(all.front()))
      throw std::runtime_error(mixed_model_revisions(
          all.front().file.string(), revision(all.front()), r.file.string(), revision(r)));
  return all;
}

bool is_bookkeeping_key(const std::string& key) {
  return key == kModelRevisionKey || key.rfind("experiment.", 0) == 0 ||
         key.rfind("output.", 0) == 0 || key == "evolution.generations" ||
         key == "guards.wall_seconds";
}

std::vector<std::string> differing_keys(const std::vector<const StoredRun*>& runs) {
  std::set<std::string> differing;
  if (runs.empty()) return {};
  const auto& first = runs.front()->keys;
  for (const StoredRun* r : runs) {
    for (const auto& [k, v] : first) {
      const auto other = r->keys.find(k);
      if (other == r->keys.end() || other->second != v) differing.insert(k);
    }
    for (const auto& [k, v] : r->keys)
      if (!first.count(k)) differing.insert(k);
  }
  std::vector<std::string> out;
  for (const std::string& k : differing)
    if (!is_bookkeeping_key(k)) out.push_back(k);
  return out;
}

std::vector<StoredRun> select_runs(std::vector<StoredRun> runs,
                                   const std::vector<std::string>& conditions) {
  for (const std::string& condition : conditions) {
    const auto equals = condition.find('=');
    if (equals == std::string::npos || equals == 0)
      throw std::runtime_error("--where " + condition + ": not KEY=VALUE");
    const std::string key = condition.substr(0, equals), wanted = condition.substr(equals + 1);
    auto same = [&](const std::string& value) {
      if (value == wanted) return true;
      char* end_a = nullptr;
      char* end_b = nullptr;
      const double a = std::strtod(value.c_str(), &end_a), b = std::strtod(wanted.c_str(), &end_b);
      return !value.empty() && !wanted.empty() && *end_a == '\0' && *end_b == '\0' && a == b;
    };
    std::vector<StoredRun> kept;
    std::set<std::string> seen;
    for (StoredRun& r : runs) {
      const std::string value = key_value(r, key);
      seen.insert(value);
      if (same(value)) kept.push_back(std::move(r));
    }
    if (kept.empty()) {
      std::string values;
      for (const std::string& v : seen) values += (values.empty() ? "" : ", ") + v;
      throw std::runtime_error("--where " + condition + ": no run has it (" + key + " is " +
                               values + ")");
    }
    runs = std::move(kept);
  }
  return runs;
}

std::string key_value(const StoredRun& run, const std::string& key) {
  if (key == "experiment") return run.experiment;
  if (key == "condition") return run.condition;
  if (key == "seed") return std::to_string(run.seed);
  if (key == "directory") return run.experiment_directory.string();
  const auto found = run.keys.find(key);
  if (found != run.keys.end()) return found->second;
  std::vector<std::string> known{"experiment", "condition", "seed", "directory"};
  for (const auto& [k, v] : run.keys) known.push_back(k);
  const auto suggestion = closest_name(key, known);
  throw std::runtime_error("unknown key '" + key + "' (not a key of " + run.file.string() +
                           "'s job" + (suggestion ? "; did you mean '" + *suggestion + "'?" : "") +
                           ")");
}

}  // namespace benthic
