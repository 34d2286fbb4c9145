#include "evo/run.hpp"

#include <stdexcept>

#include "evo/breeding.hpp"

namespace benthic {

Run::Run(RunSpec spec, const EvoParams& params, const WorldParams& world)
    : spec_(std::move(spec)),
      params_(params),
      condition_(parse_condition(spec_.condition, params.novelty)),
      descriptor_dimension_(shape_of(condition_.descriptor).dimension(world.descriptors)) {
  NextPopulation first =
      initial_population(world.input_count(), params_.evolution, spec_.seed, GenomeId{1});
  state_.population = std::move(first.individuals);
  state_.next_id = first.next_id;
  count_awaiting();
}

Run::Run(RunSpec spec, const EvoParams& params, const WorldParams& world, RunState state)
    : spec_(std::move(spec)),
      params_(params),
      condition_(parse_condition(spec_.condition, params.novelty)),
      state_(std::move(state)),
      descriptor_dimension_(shape_of(condition_.descriptor).dimension(world.descriptors)) {
  count_awaiting();
}

void Run::count_awaiting() {
  awaiting_ = 0;
  for (const Individual& ind : state_.population)
    if (ind.needs_evaluation && ind.result_source != ind.id) ++awaiting_;
}

std::vector<EvaluationTask> Run::pending_tasks() const {
  std::vector<EvaluationTask> tasks;
  for (const Individual& ind : state_.population)
    if (ind.needs_evaluation && ind.result_source != ind.id)
      tasks.push_back({spec_.index, ind.id, ind.genome, descriptor(), descriptor_dimension_});
  return tasks;
}

bool Run::record(GenomeId id, const Evaluation& evaluation) {
  for (Individual& ind : state_.population) {
    if (ind.id != id) continue;
    if (!ind.needs_evaluation || ind.result_source == ind.id) return false;
    ind.evaluation = evaluation;
    ind.result_source = ind.id;  // marks it recorded
    --awaiting_;
    return true;
  }
  return false;
}

GenerationStats Run::score() {
  if (!complete()) throw std::logic_error("Run::score: results are still missing");
  const std::size_t added = score_novelty(state_.population, state_.archive, condition_,
                                          params_.novelty, state_.generation);
  return generation_stats(state_.generation, state_.population, state_.archive.size(), added);
}

void Run::advance() {
  const int next_generation = state_.generation + 1;
  if (next_generation >= params_.evolution.generations) {
    state_.generation = next_generation;
    awaiting_ = 0;
    return;
  }
  NextPopulation next = breed(state_.population, condition_, params_.evolution, spec_.seed,
                              next_generation, state_.next_id);
  state_.population = std::move(next.individuals);
  state_.next_id = next.next_id;
  state_.generation = next_generation;
  count_awaiting();
}

}  // namespace benthic
