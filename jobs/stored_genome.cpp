#include "jobs/stored_genome.hpp"

#include <algorithm>
#include <stdexcept>

#include "io/job_file.hpp"
#include "jobs/stored_runs.hpp"

namespace benthic {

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
  if (found == population.end()) {
    std::uint64_t lo = UINT64_MAX, hi = 0;
    for (const Individual& i : population)
      lo = std::min(lo, value_of(i.id)), hi = std::max(hi, value_of(i.id));
    throw std::runtime_error(run + ": generation " + std::to_string(chosen.generation) +
                             " has no genome " + id + " (its ids are between " +
                             std::to_string(lo) + " and " + std::to_string(hi) + ")");
  }
  chosen.individual = *found;
  return chosen;
}

}  // namespace benthic
