// What a job will cost before it is submitted (`benthic plan`): evaluations, CPU time, wall time
// on N workers, memory per rank and disk, from a model of evaluation times that is either a
// documented default or measured in an earlier (pilot) experiment (docs/mpi-farm.md, "Sizing a
// job").
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "io/job/job_params.hpp"

namespace benthic {

// Mean wall seconds of one simulated evaluation, generation by generation; generations past the
// end cost what the last `tail` ones did on average.
struct EvaluationTimeModel {
  std::vector<double> mean_seconds;          // by generation
  std::vector<std::vector<double>> samples;  // every measured evaluation time, by generation
  double max_seconds = 0;                    // the longest evaluation seen (or assumed)
  double bytes_per_row = 0;                  // run-file bytes per individual row
  // Novelty-archive entries added per generation, by condition (mean over the pilot's runs of
  // that condition); a condition missing here adds at most the whole population.
  std::map<std::string, double> archive_growth;
  std::string source;  // what the numbers are
  double at(int generation) const;
};

// The default model, for this project's reference machine (docs/mpi-farm.md): 5 ms at
// generation 0, 20 ms more per generation as organisms grow, at most the evaluation of an
// organism that lives the whole duration at max_cells.
EvaluationTimeModel default_time_model(const JobParams& job);

// Measured in the run files of DIR (an experiment directory): the mean time of the simulated
// individuals of each generation over every run, the run files' bytes per row and each
// condition's archive growth. Throws
// std::runtime_error when DIR holds no finished generation.
EvaluationTimeModel measured_time_model(const std::filesystem::path& directory);

struct CostPlan {
  std::size_t runs = 0;
  double evaluations = 0;     // simulations, noise draws counted
  double cpu_seconds = 0;     // of the workers
  double master_seconds = 0;  // novelty scoring on the single master
  double wall_seconds = 0;    // on `workers` workers
  double efficiency = 0;      // cpu_seconds / (workers * wall_seconds)
  double worker_memory_bytes = 0;
  double master_memory_bytes = 0;
  double result_bytes = 0, checkpoint_bytes = 0, trajectory_bytes = 0;
};

// Simulations a run needs in one generation: every genome at generation 0; afterwards the
// children that are crossed or mutated (a plain copy reuses its parent's result), elites never.
double evaluations_in_generation(const JobParams& job, const std::string& condition,
                                 int generation);

// Archive entries a novelty run of `condition` adds per generation: the pilot's measurement,
// else at most the whole population (an upper bound: each member is archived at most once).
double archive_growth(const JobParams& job, const EvaluationTimeModel& times,
                      const std::string& condition);

CostPlan plan_job(const JobParams& job, int workers, const EvaluationTimeModel& times);

}  // namespace benthic
