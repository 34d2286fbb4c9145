// JobParams: everything a job needs, as resolved from preset, job file and command line.
// The world and the evolution come from their modules; the experiment, output and guard
// sections are defined here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/model_revision.hpp"
#include "engine/core/world_params.hpp"
#include "engine/world/evaluation_budget.hpp"
#include "evo/evo_params.hpp"

namespace benthic {

// [experiment]: which runs the job expands into (conditions x seeds).
struct ExperimentParams {
  std::string name = "experiment";
  std::vector<std::string> conditions{"survival", "nm0", "nm1", "nm2"};
  int runs_per_condition = 10;
  std::int64_t first_seed = 1;  // run seeds are first_seed, first_seed + 1, ...

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"name", "a label for the experiment, stored in every file"}, name);
    v(ParamInfo{"conditions", "conditions to run: survival, nm0, nm1, nm2 (SPEC 7)"}, conditions);
    v(ParamInfo{"runs_per_condition", "independent runs (seeds) per condition", "", 1, 1e5},
      runs_per_condition);
    v(ParamInfo{"first_seed", "seed of each condition's first run; the others follow", "", 0, 9e18},
      first_seed);
  }
};

// [output]: what is stored beside the results.
struct OutputParams {
  int trajectory_every = 50;  // the best genome of every K-th generation (and the last) is replayed
  int frame_interval = 30;    // steps between two recorded frames of a trajectory
  int checkpoints_kept = 3;   // checkpoints kept per run

  template <class V>
  void visit(V& v) {
    v(
        ParamInfo{
            "trajectory_every",
            "record the best genome's trajectory every K generations and at the last (0: never)",
            "generations", 0, 1e7},
        trajectory_every);
    v(ParamInfo{"frame_interval", "steps between two frames of a trajectory", "steps", 1, 1e7},
      frame_interval);
    v(ParamInfo{"checkpoints_kept", "checkpoints kept per run (the newest)", "", 1, 1000},
      checkpoints_kept);
  }
};

struct JobParams {
  Preset preset = Preset::paper;
  // The model revision the job's results were computed with (engine/core/model_revision.hpp):
  // the current one for a new job, the stored one for a job read back from a file (1 when the
  // file predates revisions). Not a job-file key.
  int model_revision = kModelRevision;
  WorldParams world;
  EvoParams evo;
  ExperimentParams experiment;
  OutputParams output;
  EvaluationBudget guards;  // [guards]

  // The preset key is handled by the job-file reader (it selects the defaults), not visited.
  template <class V>
  void visit(V& v) {
    world.visit(v);
    evo.visit(v);
    v.section("experiment", experiment);
    v.section("output", output);
    v.section("guards", guards);
  }
  std::vector<std::string> validate() const;
};

// Limits of one experiment, checked by JobParams::validate(): set-up creates every run's file
// and generation 0 before anything can be stopped (the paper's experiment: 40 runs, 8,000
// genomes per generation).
inline constexpr std::int64_t kMaxRuns = 1000;
inline constexpr std::int64_t kMaxGenomesPerGeneration = 200000;

JobParams job_params(Preset preset);

}  // namespace benthic
