// One run of an experiment: a condition and a seed, and its GA state (population, novelty archive,
// id counter). A run's generation step is: tasks out -> results in (any order) -> novelty ->
// archive -> statistics -> breed. Everything is a pure function of (condition, seed, parameters)
// and of the evaluations, so a run gives the same populations whichever evaluator computed them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "evo/condition.hpp"
#include "evo/evaluator.hpp"
#include "evo/evo_params.hpp"
#include "evo/generation_stats.hpp"
#include "evo/individual.hpp"
#include "evo/novelty.hpp"

namespace benthic {

struct RunSpec {
  std::size_t index = 0;  // position in the experiment
  std::string condition;  // survival, nm0, nm1, nm2
  std::uint64_t seed = 1;
  std::string name() const { return condition + "-" + std::to_string(seed); }
};

// Everything a run needs to continue: what a checkpoint stores.
struct RunState {
  int generation = 0;  // the generation of `population`
  std::vector<Individual> population;
  NoveltyArchive archive;
  GenomeId next_id = GenomeId{1};
};

class Run {
 public:
  // A new run at generation 0 (random genomes with the world's inputs). The world gives its
  // tasks the dimension of their descriptor, for the evaluations that fail.
  Run(RunSpec spec, const EvoParams& params, const WorldParams& world);
  // A run resumed from its state.
  Run(RunSpec spec, const EvoParams& params, const WorldParams& world, RunState state);

  const RunSpec& spec() const { return spec_; }
  const Condition& condition() const { return condition_; }
  const RunState& state() const { return state_; }
  int generation() const { return state_.generation; }
  // Every generation of the job has been evaluated and advanced.
  bool finished() const { return state_.generation >= params_.evolution.generations; }

  // One task per individual of the current population that needs a simulation, in id order.
  std::vector<EvaluationTask> pending_tasks() const;
  // Records a result; false when the id is not awaited (a stale or foreign result).
  bool record(GenomeId id, const Evaluation& evaluation);
  // All results of the current population are in.
  bool complete() const { return awaiting_ == 0; }

  // Scores novelty, updates the archive, computes the statistics of the current (complete)
  // generation; the scored population is `state().population` until `breed_next()`.
  GenerationStats score();
  // After score(): makes the next population and advances the generation by one; after the last
  // generation it only marks the run finished (the scored population stays, for the final
  // checkpoint).
  void advance();

  // Which descriptor this run's evaluations must measure (its condition's table row).
  Descriptor descriptor() const { return condition_.descriptor; }

 private:
  void count_awaiting();

  RunSpec spec_;
  EvoParams params_;
  Condition condition_;
  RunState state_;
  std::size_t descriptor_dimension_ = 0;
  std::size_t awaiting_ = 0;
};

}  // namespace benthic
