#include "jobs/analysis/stored_genome.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "io/store/experiment_file.hpp"
#include "io/job/job_file.hpp"
#include "io/h5/store_error.hpp"
#include "jobs/analysis/stored_runs.hpp"

namespace benthic {
namespace {

// "1-6, 9, 12-14": the ids of a population, sorted, runs of consecutive ids collapsed.
std::string id_ranges(const std::vector<Individual>& population) {
  std::vector<std::uint64_t> ids;
  for (const Individual& ind : population) ids.push_back(value_of(ind.id));
  std::sort(ids.begin(), ids.end());
  std::string text;
  for (std::size_t i = 0; i < ids.size();) {
    std::size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    text += (text.empty() ? "" : ", ") + std::to_string(ids[i]);
    if (j > i) text += "-" + std::to_string(ids[j]);
    i = j + 1;
  }
  return text;
}

// In an experiment directory (DIR/runs/NAME.h5) the file must be the run experiment.h5 lists
// under its name: a run file copied over another's is never read as that run.
void check_identity(const std::filesystem::path& path, const RunFileHeader& header) {
  const std::filesystem::path experiment = path.parent_path().parent_path() / "experiment.h5";
  if (path.parent_path().filename() != "runs" || !std::filesystem::exists(experiment)) return;
  const ExperimentRecord record = read_experiment_file(experiment);
  const std::string name = "runs/" + path.filename().string();
  for (const RunEntry& entry : record.runs)
    if (entry.file == name) {
      const std::string mismatch =
          run_identity_mismatch(header, entry.spec, record.name, record.job_json);
      if (!mismatch.empty()) throw StoreError(path, "", mismatch + "; put the run's own file back");
    }
}

}  // namespace

std::size_t best_of(const std::vector<Individual>& population) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < population.size(); ++i)
    if (population[i].evaluation.survival > population[best].evaluation.survival) best = i;
  return best;
}

std::string exact_survival(double survival) {
  return exact_number(survival);
}

StoredGenome choose_stored_genome(const std::string& run_file, int generation,
                                  const std::string& id) {
  const RunFile file =
      RunFile::open(MirroredRunFile(run_file).readable_copy(), h5::Access::read_only);
  StoredGenome chosen;
  chosen.header = file.header();
  check_identity(run_file, chosen.header);
  chosen.job = job_from_json(chosen.header.job_json, run_file + " (its job)");
  const std::string run = "run " + chosen.header.spec.name() + " (" + run_file + ")";
  const int done = file.generations_done();
  if (done == 0) throw std::runtime_error(run + " holds no generation yet");
  chosen.generation = generation < 0 ? done - 1 : generation;
  if (chosen.generation >= done)
    throw std::runtime_error(run + " has no generation " + std::to_string(chosen.generation) +
                             ": it holds generations 0.." + std::to_string(done - 1));
  const std::vector<Individual> population = file.generation(chosen.generation);
  if (population.empty())
    throw std::runtime_error(run + ": generation " + std::to_string(chosen.generation) +
                             " is empty");
  if (id == "best") {
    chosen.individual = population[best_of(population)];
    chosen.best = true;
    return chosen;
  }
  std::uint64_t wanted = 0;
  try {
    std::size_t used = 0;
    wanted = std::stoull(id, &used);
    if (used != id.size()) throw std::invalid_argument(id);
  } catch (const std::exception&) {
    throw std::runtime_error("'" + id + "' is neither `best` nor a genome id");
  }
  const auto found = std::find_if(population.begin(), population.end(),
                                  [&](const Individual& i) { return value_of(i.id) == wanted; });
  if (found == population.end())
    throw std::runtime_error(run + ": generation " + std::to_string(chosen.generation) +
                             " has no genome " + id + "; its genome ids are " +
                             id_ranges(population));
  chosen.individual = *found;
  return chosen;
}

}  // namespace benthic
