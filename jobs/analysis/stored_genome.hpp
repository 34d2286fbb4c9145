// One individual of a run file chosen as `benthic replay`, `genome` and `lineage` choose it: by
// generation (default the last stored) and id, or the best (the highest stored survival, the
// first in population order on ties).
#pragma once

#include <string>
#include <vector>

#include "evo/individual.hpp"
#include "io/job/job_params.hpp"
#include "io/store/run_file.hpp"

namespace benthic {

struct StoredGenome {
  RunFileHeader header;
  JobParams job;
  int generation = 0;
  Individual individual;
  bool best = false;
};

// `id` is "best" or a genome id of that generation. Throws std::runtime_error saying what the
// run holds when the generation or id is not there.
StoredGenome choose_stored_genome(const std::string& run_file, int generation,
                                  const std::string& id);

// The index of the best individual of a population (highest survival, first on ties).
std::size_t best_of(const std::vector<Individual>& population);

// A survival time as the shortest text that reads back to the same double.
std::string exact_survival(double survival);

}  // namespace benthic
