// A discrete-event model of the master/worker farm (docs/mpi-farm.md, "Scaling past this
// machine"): a single master that handles every result, scores and breeds every run's generations
// and writes them, and N workers that each hold the task they compute and the next one. Fed with
// evaluation times (measured in a pilot or modelled) and the master's costs, it predicts the wall
// time, the workers' efficiency and how busy the master is, to find where the master becomes the
// bottleneck.
#pragma once

#include <cstdint>
#include <vector>

#include "io/job/job_params.hpp"
#include "jobs/plan/cost_model.hpp"

namespace benthic {

// The master's costs, in seconds of its one core.
struct MasterCosts {
  double per_result = 20e-6;     // receive, decode and record a result; send the next task
  double per_generation = 0.07;  // breed, append to the run file, checkpoint (fsync) one run
  // k-NN scoring, per individual x candidate x descriptor value. Computing every distance costs
  // 0.33-1.1 ns (cache-resident archive to 30,000 Nm2 entries); distances stopped once they
  // cannot be among the k nearest (evo/novelty.cpp) 0.13-0.15 ns, on real Nm2 descriptors of a
  // small archive and on synthetic ones of large archives (tests/bench/novelty_bench). Twice
  // that, as a margin for archives less alike than those.
  double per_novelty_value = 0.3e-9;
};

struct FarmPrediction {
  int workers = 0;
  double wall_seconds = 0;
  double worker_seconds = 0;      // evaluation time summed over all tasks
  double efficiency = 0;          // worker_seconds / (workers * wall_seconds)
  double master_utilisation = 0;  // the master's busy time / wall_seconds
};

// Simulates the whole job on `workers` workers. Evaluation times of generation g are drawn from
// `times.samples[g]` when the model has samples (a pilot's), else log-normally (sigma 1) around
// times.at(g); the draws are a pure function of `seed`.
FarmPrediction simulate_farm(const JobParams& job, const EvaluationTimeModel& times, int workers,
                             const MasterCosts& costs, std::uint64_t seed = 1);

}  // namespace benthic
