// Making populations (SPEC.md §7, "Offspring", "Conditions"): conditions parse, generation 0 is
// random and reproducible, elites are copied unchanged, children are made at the configured rates
// by tournaments on the condition's objectives, unchanged genomes keep their parent's results,
// and a population is a pure function of (run seed, generation, scored population), whatever the
// order its members are made in.
#include "evo/breeding.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "evo/initial_genome.hpp"

namespace benthic {
namespace {

constexpr std::uint64_t kRunSeed = 2016;

// A scored population: survival increasing with the index, novelty decreasing.
std::vector<Individual> scored_population(const EvolutionParams& params, int input_count = 9) {
  std::vector<Individual> population =
      initial_population(input_count, params, kRunSeed, GenomeId{1}).individuals;
  const double n = static_cast<double>(population.size());
  for (std::size_t i = 0; i < population.size(); ++i) {
    population[i].evaluation.survival = 10.0 + static_cast<double>(i);
    population[i].evaluation.descriptor = {static_cast<double>(i), 1.0};
    population[i].evaluation.seconds = 0.5;
    population[i].result_source = population[i].id;  // as recording its evaluation does
    population[i].novelty = n - static_cast<double>(i);
  }
  return population;
}

EvolutionParams with_regulatory(int regulatory, Preset preset = Preset::paper) {
  EvolutionParams params = evo_params(preset).evolution;
  params.initial_regulatory = regulatory;
  return params;
}

TEST(Condition, ParsesThePapersFourConditions) {
  const NoveltyParams novelty;
  const Condition survival = parse_condition("survival", novelty);
  EXPECT_EQ(survival.objectives, std::vector<Objective>{Objective::survival});
  EXPECT_FALSE(survival.uses_novelty());
  const Descriptor descriptors[] = {Descriptor::nm0, Descriptor::nm1, Descriptor::nm2};
  const double thresholds[] = {0.1, 1.0, 3.0};
  for (int i = 0; i < 3; ++i) {
    const Condition c =
        parse_condition(condition_rows()[static_cast<std::size_t>(i + 1)].name, novelty);
    EXPECT_EQ(c.objectives, (std::vector<Objective>{Objective::survival, Objective::novelty}));
    EXPECT_TRUE(c.uses_novelty());
    EXPECT_EQ(c.descriptor, descriptors[i]);
    EXPECT_EQ(c.archive_threshold, thresholds[i]);
    EXPECT_EQ(c.name, condition_rows()[static_cast<std::size_t>(i + 1)].name);
  }
}

TEST(Condition, AnUnknownNameIsAClearError) {
  try {
    parse_condition("nm3", NoveltyParams{});
    FAIL() << "nm3 parsed";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("\"nm3\""));
    EXPECT_THAT(e.what(), testing::HasSubstr("survival, nm0, nm1, nm2"));
  }
}

TEST(InitialPopulation, IsRandomWithinRangesNumberedInOrderAndReproducible) {
  for (const int inputs : {9, 10}) {
    const EvolutionParams params = with_regulatory(2);
    const NextPopulation first = initial_population(inputs, params, kRunSeed, GenomeId{5});
    ASSERT_EQ(first.individuals.size(), 200u);
    EXPECT_EQ(first.next_id, GenomeId{205});
    for (std::size_t i = 0; i < first.individuals.size(); ++i) {
      const Individual& individual = first.individuals[i];
      EXPECT_EQ(individual.id, GenomeId{5 + i});
      EXPECT_EQ(individual.made_by, Operator::initial);
      EXPECT_TRUE(individual.parents.empty());
      EXPECT_TRUE(individual.needs_evaluation);
      EXPECT_EQ(individual.result_source, kNoGenome);
      const Genome& g = individual.genome;
      EXPECT_EQ(g.inputs.size(), static_cast<std::size_t>(inputs));
      EXPECT_EQ(g.outputs.size(), static_cast<std::size_t>(kOutputs));
      EXPECT_EQ(g.regulatory.size(), 2u);
      for (const auto* list : {&g.inputs, &g.outputs, &g.regulatory})
        for (const Protein& p : *list)
          for (const int tag : {p.id, p.enh, p.inh}) {
            EXPECT_GE(tag, 0);
            EXPECT_LE(tag, kTagPrecision);
          }
      for (const double c : {g.beta, g.delta}) {
        EXPECT_GE(c, params.coefficient_min);
        EXPECT_LT(c, params.coefficient_max);
      }
    }
    EXPECT_NE(first.individuals[0].genome, first.individuals[1].genome);
    EXPECT_EQ(initial_population(inputs, params, kRunSeed, GenomeId{5}).individuals,
              first.individuals);
    EXPECT_NE(initial_population(inputs, params, kRunSeed + 1, GenomeId{5}).individuals[0].genome,
              first.individuals[0].genome);
  }
  EXPECT_THROW(initial_population(8, EvolutionParams{}, kRunSeed, GenomeId{1}),
               std::invalid_argument);
}

TEST(InitialPopulation, TagsAndCoefficientsAreUniform) {
  // Mean of a uniform tag in {0..32} is 16 (variance 90.67); of a coefficient in [0.5, 2), 1.25.
  const EvolutionParams params = with_regulatory(0);
  double tags = 0, tag_count = 0, coefficients = 0, coefficient_count = 0;
  for (const Individual& individual :
       initial_population(9, params, kRunSeed, GenomeId{1}).individuals) {
    for (const auto* list : {&individual.genome.inputs, &individual.genome.outputs})
      for (const Protein& p : *list) tags += p.id + p.enh + p.inh, tag_count += 3;
    coefficients += individual.genome.beta + individual.genome.delta, coefficient_count += 2;
  }
  EXPECT_NEAR(tags / tag_count, 16.0, 5 * std::sqrt(90.67 / tag_count));
  EXPECT_NEAR(coefficients / coefficient_count, 1.25, 5 * std::sqrt(0.1875 / coefficient_count));
}

TEST(Elites, BestRuleCopiesTheBestSurvivalUnchanged) {
  const EvolutionParams params = with_regulatory(1);
  const std::vector<Individual> scored = scored_population(params);
  const Condition nm2 = parse_condition("nm2", NoveltyParams{});
  const NextPopulation next = breed(scored, nm2, params, kRunSeed, 1, GenomeId{1000});
  const Individual& best = scored.back();  // the highest survival
  const Individual& elite = next.individuals[0];
  EXPECT_EQ(elite.made_by, Operator::elite);
  EXPECT_EQ(elite.id, GenomeId{1000});
  EXPECT_EQ(elite.genome, best.genome);
  EXPECT_EQ(elite.parents, std::vector<GenomeId>{best.id});
  EXPECT_FALSE(elite.needs_evaluation);
  EXPECT_EQ(elite.evaluation, best.evaluation);
  EXPECT_EQ(elite.result_source, best.id);
  EXPECT_NE(next.individuals[1].made_by, Operator::elite);
}

TEST(Elites, PerObjectiveRuleCopiesTheBestOnEachObjective) {
  EvolutionParams params = with_regulatory(1, Preset::original_2016);
  const std::vector<Individual> scored = scored_population(params);
  const Condition nm1 = parse_condition("nm1", NoveltyParams{});
  EXPECT_EQ(elite_indices(scored, nm1, EliteRule::per_objective),
            (std::vector<std::size_t>{scored.size() - 1, 0}));
  const NextPopulation next = breed(scored, nm1, params, kRunSeed, 1, GenomeId{1000});
  EXPECT_EQ(next.individuals[0].genome, scored.back().genome);
  EXPECT_EQ(next.individuals[1].genome, scored.front().genome);  // the highest novelty
  EXPECT_EQ(next.individuals[1].made_by, Operator::elite);
  EXPECT_NE(next.individuals[2].made_by, Operator::elite);
  // A survival-only condition has one objective, hence one elite.
  EXPECT_EQ(
      elite_indices(scored, parse_condition("survival", NoveltyParams{}), EliteRule::per_objective)
          .size(),
      1u);
}

TEST(Breeding, NumbersMembersInOrderAndReturnsTheNextFreeId) {
  const EvolutionParams params = with_regulatory(1);
  const NextPopulation next = breed(scored_population(params), parse_condition("survival", {}),
                                    params, kRunSeed, 1, GenomeId{201});
  ASSERT_EQ(next.individuals.size(), 200u);
  for (std::size_t i = 0; i < next.individuals.size(); ++i)
    EXPECT_EQ(next.individuals[i].id, GenomeId{201 + i});
  EXPECT_EQ(next.next_id, GenomeId{401});
}

TEST(Breeding, IsDeterministicAndIndependentOfTheOrderMembersAreMade) {
  for (const Preset preset : {Preset::paper, Preset::original_2016}) {
    const EvolutionParams params = with_regulatory(3, preset);
    const std::vector<Individual> scored = scored_population(params);
    const Condition nm0 = parse_condition("nm0", NoveltyParams{});
    const NextPopulation once = breed(scored, nm0, params, kRunSeed, 7, GenomeId{201});
    EXPECT_EQ(breed(scored, nm0, params, kRunSeed, 7, GenomeId{201}).individuals, once.individuals);

    const Breeder breeder(scored, nm0, params, kRunSeed, 7);
    for (std::size_t i = once.individuals.size(); i-- > 0;)
      EXPECT_EQ(breeder.make(i, GenomeId{201 + i}), once.individuals[i]) << "member " << i;

    // Another generation or run seed breeds another population.
    EXPECT_NE(breed(scored, nm0, params, kRunSeed, 8, GenomeId{201}).individuals, once.individuals);
    EXPECT_NE(breed(scored, nm0, params, kRunSeed + 1, 7, GenomeId{201}).individuals,
              once.individuals);
  }
}

TEST(Breeding, ChildrenAreCrossedAndMutatedAtTheConfiguredRates) {
  const EvolutionParams params = with_regulatory(2);
  const std::vector<Individual> scored = scored_population(params);
  const Condition nm1 = parse_condition("nm1", NoveltyParams{});
  double children = 0, crossed = 0, mutated = 0;
  for (int generation = 1; generation <= 40; ++generation)
    for (const Individual& child :
         breed(scored, nm1, params, kRunSeed, generation, GenomeId{1000}).individuals) {
      if (child.made_by == Operator::elite) continue;
      children += 1;
      const bool x =
          child.made_by == Operator::crossover || child.made_by == Operator::crossover_mutation;
      const bool m =
          child.made_by == Operator::mutation || child.made_by == Operator::crossover_mutation;
      crossed += x;
      mutated += m;
      EXPECT_EQ(child.parents.size(), x ? 2u : 1u);
    }
  EXPECT_NEAR(crossed / children, params.crossover_rate, 5 * std::sqrt(0.3 * 0.7 / children));
  EXPECT_NEAR(mutated / children, params.mutation_rate, 5 * std::sqrt(0.75 * 0.25 / children));
}

TEST(Breeding, UnchangedGenomesKeepTheirParentsResultsAndChangedOnesNeedEvaluating) {
  const EvolutionParams params = with_regulatory(2);
  const std::vector<Individual> scored = scored_population(params);
  auto parent_of = [&](GenomeId id) -> const Individual& {
    return scored[static_cast<std::size_t>(value_of(id) - 1)];  // ids 1..200 in order
  };
  int copies = 0, evaluated = 0;
  for (int generation = 1; generation <= 10; ++generation)
    for (const Individual& child : breed(scored, parse_condition("survival", {}), params, kRunSeed,
                                         generation, GenomeId{1000})
                                       .individuals) {
      if (child.made_by == Operator::copy) {
        ++copies;
        EXPECT_FALSE(child.needs_evaluation);
        EXPECT_EQ(child.genome, parent_of(child.parents[0]).genome);
      }
      if (child.needs_evaluation) {
        ++evaluated;
        EXPECT_EQ(child.result_source, kNoGenome) << "not evaluated yet";
        for (const GenomeId parent : child.parents)
          EXPECT_NE(child.genome, parent_of(parent).genome);
      } else {
        const Individual* source = nullptr;
        for (const GenomeId parent : child.parents)
          if (parent_of(parent).genome == child.genome) source = &parent_of(parent);
        ASSERT_NE(source, nullptr) << "a reused result must come from an identical parent";
        EXPECT_EQ(child.evaluation, source->evaluation);
        EXPECT_EQ(child.result_source, source->id);
      }
    }
  // About 0.7 * 0.25 of the children are plain copies.
  EXPECT_GT(copies, 200);
  EXPECT_GT(evaluated, 1000);
}

TEST(Breeding, AReusedResultNamesTheGenomeThatWasSimulated) {
  // Parents that reused results themselves: their children point past them to the simulation.
  const EvolutionParams params = with_regulatory(2);
  std::vector<Individual> scored = scored_population(params);
  for (std::size_t i = 0; i < scored.size(); ++i) scored[i].result_source = GenomeId{5000 + i};
  int reused = 0;
  for (const Individual& child :
       breed(scored, parse_condition("survival", {}), params, kRunSeed, 1, GenomeId{1000})
           .individuals) {
    if (child.needs_evaluation) continue;
    ++reused;
    // The source is the first parent (in order) with the child's genome; ids are 1..200 in order.
    std::size_t parent = scored.size();
    for (const GenomeId id : child.parents) {
      const auto index = static_cast<std::size_t>(value_of(id) - 1);
      if (parent == scored.size() && scored[index].genome == child.genome) parent = index;
    }
    ASSERT_LT(parent, scored.size());
    EXPECT_EQ(child.result_source, GenomeId{5000 + parent});
  }
  EXPECT_GT(reused, 10);
}

TEST(Breeding, ParentsWinTournamentsOnAnObjectiveDrawnUniformly) {
  // Ten individuals, survival rank = index from the top, novelty rank reversed: a parent is the
  // i-th best survival with probability (T(i) + T(n + 1 - i)) / 2, T the tournament's law.
  EvolutionParams params = with_regulatory(0);
  params.population = 10;
  const std::vector<Individual> scored = scored_population(params);
  const Condition nm0 = parse_condition("nm0", NoveltyParams{});
  const double n = 10;
  auto tournament_law = [&](double rank) {
    return (std::pow(n - rank + 1, 3) - std::pow(n - rank, 3)) / std::pow(n, 3);
  };
  std::vector<double> counts(10, 0.0);
  double draws = 0;
  for (int generation = 1; generation <= 4000; ++generation)
    for (const Individual& child :
         breed(scored, nm0, params, kRunSeed, generation, GenomeId{100}).individuals) {
      if (child.made_by == Operator::elite) continue;
      counts[static_cast<std::size_t>(value_of(child.parents[0]) - 1)] += 1;
      draws += 1;
    }
  double chi2 = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double survival_rank = n - static_cast<double>(i);  // index 9 is the best survival
    const double p =
        0.5 * tournament_law(survival_rank) + 0.5 * tournament_law(n + 1 - survival_rank);
    chi2 += (counts[i] - draws * p) * (counts[i] - draws * p) / (draws * p);
  }
  EXPECT_LT(chi2, 27.88);  // chi-square, 9 degrees of freedom, p = 0.001

  // On survival only, the best survival is chosen as in a plain tournament.
  double best = 0, total = 0;
  for (int generation = 1; generation <= 2000; ++generation)
    for (const Individual& child :
         breed(scored, parse_condition("survival", {}), params, kRunSeed, generation, GenomeId{100})
             .individuals) {
      if (child.made_by == Operator::elite) continue;
      best += child.parents[0] == scored.back().id;
      total += 1;
    }
  EXPECT_NEAR(best / total, tournament_law(1), 5 * std::sqrt(0.271 * 0.729 / total));
}

TEST(Breeding, TheCapHoldsOverGenerationsWhenItHoldsEverywhere) {
  EvolutionParams params = with_regulatory(3);
  params.regulatory_cap = 4;
  params.add_weight = 0.6, params.delete_weight = 0.1, params.modify_weight = 0.3;
  std::vector<Individual> population = scored_population(params);
  const Condition survival = parse_condition("survival", {});
  GenomeId next_id{1000};
  for (int generation = 1; generation <= 20; ++generation) {
    NextPopulation next = breed(population, survival, params, kRunSeed, generation, next_id);
    next_id = next.next_id;
    for (Individual& individual : next.individuals) {
      EXPECT_LE(static_cast<int>(individual.genome.regulatory.size()), params.regulatory_cap);
      individual.evaluation.survival = static_cast<double>(individual.genome.regulatory.size());
    }
    population = std::move(next.individuals);
  }
}

}  // namespace
}  // namespace benthic
