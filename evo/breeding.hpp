// Making a run's populations (SPEC.md §7, "Offspring"): generation 0 from random genomes, and each
// next population from a scored one. A run's generation step is
//     evaluate the individuals that need it -> score_novelty (novelty.hpp) -> breed -> repeat.
// Every member of a new population draws from its own stream, keyed by (run seed, generation,
// index), so a population is reproducible and its members can be made in any order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/core/random.hpp"
#include "evo/condition.hpp"
#include "evo/evo_params.hpp"
#include "evo/individual.hpp"

namespace benthic {

struct NextPopulation {
  std::vector<Individual> individuals;
  GenomeId next_id = kNoGenome;  // the run's first id not yet assigned
};

// Generation 0: params.population random genomes (initial_genome.hpp) with `input_count` inputs,
// member i drawn from RandomStream(run_seed, Purpose::initial_population, i) and numbered
// first_id + i.
NextPopulation initial_population(int input_count, const EvolutionParams& params,
                                  std::uint64_t run_seed, GenomeId first_id);

// The indices in `scored` of the elites: rule best, the highest survival; rule per-objective, the
// best on each of the condition's objectives in order (the same individual may be copied twice).
// Ties go to the lowest index.
std::vector<std::size_t> elite_indices(std::span<const Individual> scored,
                                       const Condition& condition, EliteRule rule);

// Makes the members of the population that follows `scored` (whose evaluation and novelty are
// filled). `generation` is the number of the population being made. The Breeder keeps references
// to its arguments: they must outlive it.
class Breeder {
 public:
  Breeder(std::span<const Individual> scored, const Condition& condition,
          const EvolutionParams& params, std::uint64_t run_seed, int generation);

  std::size_t elite_count() const { return elites_.size(); }

  // Member `index` of the new population, numbered `id`, a pure function of the constructor's
  // arguments and `index`:
  //  - index < elite_count(): a copy of elite `index`, unchanged, with its evaluation;
  //  - otherwise a child: parent 1 and parent 2 each win a tournament on an objective drawn
  //    uniformly among the condition's; crossover(p1, p2) with probability crossover_rate, else a
  //    copy of p1; then mutated with probability mutation_rate. Its stream is
  //    RandomStream(run_seed, Purpose::breeding, generation, index).
  // A member whose genome equals that of a parent (an elite, a child neither crossed nor mutated,
  // or one whose operators happened to change nothing) takes that parent's evaluation and does
  // not need evaluating: evaluation is a pure function of the genome (SPEC §8).
  Individual make(std::size_t index, GenomeId id) const;

 private:
  std::size_t pick_parent(RandomStream& rng) const;

  std::span<const Individual> scored_;
  const EvolutionParams& params_;
  std::uint64_t run_seed_;
  int generation_;
  std::vector<std::size_t> elites_;
  std::vector<std::vector<double>> objective_values_;  // per objective of the condition
};

// The next population: params.population members (elites first), member i numbered first_id + i.
NextPopulation breed(std::span<const Individual> scored, const Condition& condition,
                     const EvolutionParams& params, std::uint64_t run_seed, int generation,
                     GenomeId first_id);

}  // namespace benthic
