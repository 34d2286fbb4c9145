// What to evaluate, apart from how (DESIGN.md): the GA hands tasks to an Evaluator and takes
// results back in any order; a serial implementation runs them in this process, the MPI farm
// (jobs/) on worker ranks. Results are always applied by (run, genome id), never by arrival order.
#pragma once

#include <cstddef>
#include <deque>
#include <optional>

#include "engine/core/world_params.hpp"
#include "engine/world/evaluation_budget.hpp"
#include "evo/condition.hpp"
#include "evo/individual.hpp"

namespace benthic {

struct EvaluationTask {
  std::size_t run = 0;  // index of the run in the experiment
  GenomeId genome_id = kNoGenome;
  Genome genome;
  Descriptor descriptor = Descriptor::none;  // the descriptor the run's condition needs
  std::size_t descriptor_dimension = 0;      // its values: a failed evaluation's zeros
};

struct EvaluationOutcome {
  std::size_t run = 0;
  GenomeId genome_id = kNoGenome;
  Evaluation evaluation;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual void submit(EvaluationTask task) = 0;
  // Blocks until one submitted task has a result; nullopt when none is in flight.
  virtual std::optional<EvaluationOutcome> next_result() = 0;
  virtual std::size_t in_flight() const = 0;
};

// Simulates one genome and turns the result into an Evaluation: survival, the descriptor the
// task asks for, and the failure flag and reason (a throwing or non-finite simulation, or one
// over budget, is a failed evaluation with survival 0). With world.noise_draws = K > 1, the
// median survival over the noise seeds noise_seed .. noise_seed + K - 1, the descriptors of the
// median draw (the lower middle one for even K), failed if any draw fails. A pure function of its
// arguments, but for `seconds`.
Evaluation evaluate_genome(const WorldParams& world, const Genome& genome, Descriptor descriptor,
                           const EvaluationBudget& budget);

// Evaluates each task in this process, first in first out, when its result is asked for.
class SerialEvaluator final : public Evaluator {
 public:
  SerialEvaluator(const WorldParams& world, const EvaluationBudget& budget)
      : world_(world), budget_(budget) {}
  void submit(EvaluationTask task) override { queue_.push_back(std::move(task)); }
  std::optional<EvaluationOutcome> next_result() override;
  std::size_t in_flight() const override { return queue_.size(); }

 private:
  WorldParams world_;
  EvaluationBudget budget_;
  std::deque<EvaluationTask> queue_;
};

}  // namespace benthic
