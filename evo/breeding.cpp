#include "evo/breeding.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/core/random.hpp"
#include "evo/crossover.hpp"
#include "evo/initial_genome.hpp"
#include "evo/mutation.hpp"
#include "evo/selection.hpp"

namespace benthic {
namespace {

double objective_value(const Individual& individual, Objective objective) {
  return objective == Objective::survival ? individual.evaluation.survival : individual.novelty;
}

std::size_t best_on(std::span<const Individual> scored, Objective objective) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < scored.size(); ++i)
    if (objective_value(scored[i], objective) > objective_value(scored[best], objective)) best = i;
  return best;
}

// The new individual reuses `source`'s simulation.
void take_evaluation(Individual& individual, const Individual& source) {
  individual.needs_evaluation = false;
  individual.result_source = source.result_source == kNoGenome ? source.id : source.result_source;
  individual.evaluation = source.evaluation;
}

Operator operator_of(bool crossed, bool mutated) {
  if (crossed) return mutated ? Operator::crossover_mutation : Operator::crossover;
  return mutated ? Operator::mutation : Operator::copy;
}

}  // namespace

NextPopulation initial_population(int input_count, const EvolutionParams& params,
                                  std::uint64_t run_seed, GenomeId first_id) {
  NextPopulation next;
  const auto size = static_cast<std::size_t>(std::max(0, params.population));
  next.individuals.reserve(size);
  for (std::size_t i = 0; i < size; ++i) {
    RandomStream rng(run_seed, Purpose::initial_population, i);
    Individual& individual = next.individuals.emplace_back();
    individual.id = first_id + i;
    individual.genome = initial_genome(input_count, params, rng);
    individual.made_by = Operator::initial;
  }
  next.next_id = first_id + size;
  return next;
}

std::vector<std::size_t> elite_indices(std::span<const Individual> scored,
                                       const Condition& condition, EliteRule rule) {
  if (scored.empty()) return {};
  if (rule == EliteRule::best) return {best_on(scored, Objective::survival)};
  std::vector<std::size_t> elites;
  for (Objective objective : condition.objectives) elites.push_back(best_on(scored, objective));
  return elites;
}

Breeder::Breeder(std::span<const Individual> scored, const Condition& condition,
                 const EvolutionParams& params, std::uint64_t run_seed, int generation)
    : scored_(scored),
      params_(params),
      run_seed_(run_seed),
      generation_(generation),
      elites_(elite_indices(scored, condition, params.elites)) {
  if (scored.empty()) throw std::invalid_argument("breeding from an empty population");
  if (condition.objectives.empty()) throw std::invalid_argument("a condition without objectives");
  for (Objective objective : condition.objectives) {
    std::vector<double>& values = objective_values_.emplace_back();
    values.reserve(scored.size());
    for (const Individual& individual : scored)
      values.push_back(objective_value(individual, objective));
  }
}

std::size_t Breeder::pick_parent(RandomStream& rng) const {
  const std::size_t objective = rng.below(objective_values_.size());
  return tournament(objective_values_[objective], params_.tournament, rng);
}

Individual Breeder::make(std::size_t index, GenomeId id) const {
  Individual child;
  child.id = id;
  if (index < elites_.size()) {
    const Individual& elite = scored_[elites_[index]];
    child.genome = elite.genome;
    child.parents = {elite.id};
    child.made_by = Operator::elite;
    take_evaluation(child, elite);
    return child;
  }

  RandomStream rng(run_seed_, Purpose::breeding, static_cast<std::uint64_t>(generation_), index);
  const Individual& parent1 = scored_[pick_parent(rng)];
  const Individual* parent2 = nullptr;
  const bool crossed = rng.bernoulli(params_.crossover_rate);
  if (crossed) {
    parent2 = &scored_[pick_parent(rng)];
    child.genome = crossover(parent1.genome, parent2->genome, params_, rng);
    child.parents = {parent1.id, parent2->id};
  } else {
    child.genome = parent1.genome;
    child.parents = {parent1.id};
  }
  const bool mutated = rng.bernoulli(params_.mutation_rate);
  if (mutated) mutate(child.genome, params_, rng);
  child.made_by = operator_of(crossed, mutated);

  if (child.genome == parent1.genome)
    take_evaluation(child, parent1);
  else if (parent2 && child.genome == parent2->genome)
    take_evaluation(child, *parent2);
  return child;
}

NextPopulation breed(std::span<const Individual> scored, const Condition& condition,
                     const EvolutionParams& params, std::uint64_t run_seed, int generation,
                     GenomeId first_id) {
  const Breeder breeder(scored, condition, params, run_seed, generation);
  NextPopulation next;
  const auto size = static_cast<std::size_t>(std::max(0, params.population));
  next.individuals.reserve(size);
  for (std::size_t i = 0; i < size; ++i) next.individuals.push_back(breeder.make(i, first_id + i));
  next.next_id = first_id + size;
  return next;
}

}  // namespace benthic
