// JobParams: everything a job needs, as resolved from preset, job file and command line.
// The world and the evolution come from their modules; the experiment, output and guard
// sections are defined here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/model_revision.hpp"
#include "engine/core/world_params.hpp"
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

// [guards]: budgets of one evaluation; an evaluation over budget is recorded as failed.
struct GuardParams {
  int max_steps = 0;  // 0: the steps implied by world.duration / world.dt
  // A safety net against a runaway evaluation, not a limit of the model: an evaluation is
  // already bounded by world.duration and world.max_cells (about 3 minutes at most on one core
  // of the machine in docs/benchmarks.md). An evaluation stopped by it depends on the machine and
  // its load, so the default is generous (600 s failed evaluations on a loaded node); 0 turns it
  // off, for results that depend on nothing but the job.
  double wall_seconds = 3600.0;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"max_steps", "step budget of one evaluation (0: duration / dt)", "steps", 0, 2e9},
      max_steps);
    v(ParamInfo{"wall_seconds",
                "wall-clock budget of one evaluation (0: none); an evaluation over it depends on "
                "the machine's load",
                "s", 0, 1e7},
      wall_seconds);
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
  GuardParams guards;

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
