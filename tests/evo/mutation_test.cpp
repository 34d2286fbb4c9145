// GRNEAT mutation (SPEC.md §7): the three kinds occur at their weights, each kind does what it
// says and nothing else, and every tag and coefficient stays in its range.
#include "evo/mutation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "evo/initial_genome.hpp"

namespace benthic {
namespace {

// Critical values of the chi-square distribution at p = 0.001, by degrees of freedom.
double chi_square_critical(int dof) {
  static constexpr std::array<double, 6> kCritical{0, 10.83, 13.82, 16.27, 18.47, 20.52};
  return kCritical.at(static_cast<std::size_t>(dof));
}

double chi_square(const std::vector<double>& observed, const std::vector<double>& expected) {
  double chi2 = 0;
  for (std::size_t i = 0; i < observed.size(); ++i)
    chi2 += (observed[i] - expected[i]) * (observed[i] - expected[i]) / expected[i];
  return chi2;
}

Genome genome_with_regulatory(int regulatory, std::uint64_t seed = 7) {
  EvolutionParams params;
  params.initial_regulatory = regulatory;
  RandomStream rng(seed, Purpose::test);
  return initial_genome(9, params, rng);
}

EvolutionParams only(MutationKind kind, EvolutionParams params = {}) {
  params.delete_weight = kind == MutationKind::delete_regulatory;
  params.add_weight = kind == MutationKind::add_regulatory;
  params.modify_weight = kind == MutationKind::modify;
  return params;
}

// All tags of all proteins (inputs, outputs, regulatory) then beta and delta.
std::vector<double> parameters(const Genome& g) {
  std::vector<double> values;
  for (const auto* list : {&g.inputs, &g.outputs, &g.regulatory})
    for (const Protein& p : *list)
      values.insert(values.end(), {1.0 * p.id, 1.0 * p.enh, 1.0 * p.inh});
  values.push_back(g.beta);
  values.push_back(g.delta);
  return values;
}

bool all_in_range(const Genome& g, const EvolutionParams& params) {
  for (const auto* list : {&g.inputs, &g.outputs, &g.regulatory})
    for (const Protein& p : *list)
      for (int tag : {p.id, p.enh, p.inh})
        if (tag < 0 || tag > kTagPrecision) return false;
  auto in = [&](double c) { return c >= params.coefficient_min && c <= params.coefficient_max; };
  return in(g.beta) && in(g.delta);
}

void expect_kinds_at_weights(const EvolutionParams& params) {
  const int draws = 30000;
  std::vector<double> counts(3, 0.0);
  RandomStream rng(11, Purpose::test);
  const Genome start = genome_with_regulatory(5);
  for (int i = 0; i < draws; ++i) {
    Genome g = start;
    counts[static_cast<std::size_t>(mutate(g, params, rng))] += 1;
  }
  const std::vector<double> expected{draws * params.delete_weight, draws * params.add_weight,
                                     draws * params.modify_weight};
  EXPECT_LT(chi_square(counts, expected), chi_square_critical(2))
      << counts[0] << " " << counts[1] << " " << counts[2];
}

TEST(Mutation, PaperKindsOccurAtTheirWeights) {
  expect_kinds_at_weights(EvolutionParams{});
}

TEST(Mutation, Original2016KindsOccurAtTheirWeights) {
  expect_kinds_at_weights(evo_params(Preset::original_2016).evolution);
}

TEST(Mutation, DeleteRemovesOneUniformlyChosenRegulatoryProteinAndNothingElse) {
  Genome start = genome_with_regulatory(0);
  for (int i = 0; i < 5; ++i) start.regulatory.push_back({i, 2 * i, 3 * i});  // distinct proteins
  const EvolutionParams params = only(MutationKind::delete_regulatory);
  const int draws = 10000;
  std::vector<double> removed(5, 0.0);
  RandomStream rng(3, Purpose::test);
  for (int d = 0; d < draws; ++d) {
    Genome g = start;
    EXPECT_EQ(mutate(g, params, rng), MutationKind::delete_regulatory);
    ASSERT_EQ(g.regulatory.size(), 4u);
    EXPECT_EQ(g.inputs, start.inputs);
    EXPECT_EQ(g.outputs, start.outputs);
    EXPECT_EQ(g.beta, start.beta);
    EXPECT_EQ(g.delta, start.delta);
    // The survivors keep their order: the first missing id is the removed one.
    int gone = 4;
    for (int i = 0; i < 4; ++i)
      if (g.regulatory[static_cast<std::size_t>(i)].id != i) {
        gone = i;
        break;
      }
    std::vector<Protein> expected = start.regulatory;
    expected.erase(expected.begin() + gone);
    ASSERT_EQ(g.regulatory, expected);
    removed[static_cast<std::size_t>(gone)] += 1;
  }
  EXPECT_LT(chi_square(removed, std::vector<double>(5, draws / 5.0)), chi_square_critical(4));
}

TEST(Mutation, DeleteWithoutRegulatoryProteinsChangesNothing) {
  const Genome start = genome_with_regulatory(0);
  RandomStream rng(4, Purpose::test);
  Genome g = start;
  EXPECT_EQ(mutate(g, only(MutationKind::delete_regulatory), rng), MutationKind::delete_regulatory);
  EXPECT_EQ(g, start);
}

TEST(Mutation, AddAppendsOneRandomRegulatoryProteinInRange) {
  const Genome start = genome_with_regulatory(3);
  const EvolutionParams params = only(MutationKind::add_regulatory);
  RandomStream rng(5, Purpose::test);
  for (int d = 0; d < 1000; ++d) {
    Genome g = start;
    EXPECT_EQ(mutate(g, params, rng), MutationKind::add_regulatory);
    ASSERT_EQ(g.regulatory.size(), 4u);
    EXPECT_TRUE(std::equal(start.regulatory.begin(), start.regulatory.end(), g.regulatory.begin()));
    EXPECT_EQ(g.inputs, start.inputs);
    EXPECT_EQ(g.outputs, start.outputs);
    EXPECT_TRUE(all_in_range(g, params));
  }
}

TEST(Mutation, AddAtTheCapDoesNothingWhenTheCapHoldsEverywhere) {
  EvolutionParams params = only(MutationKind::add_regulatory);
  params.regulatory_cap = 4;
  const Genome start = genome_with_regulatory(4);
  RandomStream rng(6, Purpose::test);
  Genome g = start;
  mutate(g, params, rng);
  EXPECT_EQ(g, start);

  params.cap_scope = CapScope::crossover_only;  // original-2016: mutation ignores the cap
  mutate(g, params, rng);
  EXPECT_EQ(g.regulatory.size(), 5u);
}

TEST(Mutation, OneParameterModifyChangesAtMostOneParameterChosenUniformly) {
  const Genome start = genome_with_regulatory(3);
  const EvolutionParams params = only(MutationKind::modify);
  const std::size_t tags = 3 * start.protein_count(), slots = tags + 2;
  // Categories: nothing changed (a tag redrawn to its old value), input tags, output tags,
  // regulatory tags, beta, delta.
  const std::size_t input_tags = 3 * start.inputs.size(), output_tags = 3 * start.outputs.size();
  const int draws = 40000;
  std::vector<double> observed(6, 0.0);
  RandomStream rng(8, Purpose::test);
  const std::vector<double> before = parameters(start);
  for (int d = 0; d < draws; ++d) {
    Genome g = start;
    mutate(g, params, rng);
    ASSERT_EQ(g.regulatory.size(), start.regulatory.size());
    ASSERT_TRUE(all_in_range(g, params));
    const std::vector<double> after = parameters(g);
    std::vector<std::size_t> changed;
    for (std::size_t i = 0; i < slots; ++i)
      if (after[i] != before[i]) changed.push_back(i);
    ASSERT_LE(changed.size(), 1u);
    if (changed.empty()) {
      observed[0] += 1;
    } else {
      const std::size_t i = changed[0];
      observed[i < input_tags                 ? 1
               : i < input_tags + output_tags ? 2
               : i < tags                     ? 3
               : i == tags                    ? 4
                                              : 5] += 1;
    }
  }
  const double per_slot = draws / static_cast<double>(slots), same = 1.0 / (kTagPrecision + 1);
  const std::vector<double> expected{per_slot * tags * same,
                                     per_slot * input_tags * (1 - same),
                                     per_slot * output_tags * (1 - same),
                                     per_slot * (tags - input_tags - output_tags) * (1 - same),
                                     per_slot,
                                     per_slot};
  EXPECT_LT(chi_square(observed, expected), chi_square_critical(5));
}

TEST(Mutation, PerProteinModifyChangesTheExpectedNumberOfProteinsAndCoefficients) {
  const EvolutionParams params =
      only(MutationKind::modify, evo_params(Preset::original_2016).evolution);
  const Genome start = genome_with_regulatory(3);
  const double n = static_cast<double>(start.protein_count());
  const double rate = 3.0 / (n + 2);
  // A selected protein changes when the tag index is one of the three real ones (3/4) and the
  // redrawn value differs (32/33); the fourth index leaves it unchanged.
  const double protein_changes = rate * 0.75 * kTagPrecision / (kTagPrecision + 1);
  const int draws = 20000;
  double proteins_changed = 0, coefficients_changed = 0;
  RandomStream rng(9, Purpose::test);
  for (int d = 0; d < draws; ++d) {
    Genome g = start;
    mutate(g, params, rng);
    ASSERT_EQ(g.regulatory.size(), start.regulatory.size());
    ASSERT_TRUE(all_in_range(g, params));
    for (const auto& [now, was] :
         {std::pair{&g.inputs, &start.inputs}, std::pair{&g.outputs, &start.outputs},
          std::pair{&g.regulatory, &start.regulatory}})
      for (std::size_t i = 0; i < was->size(); ++i) {
        const Protein a = (*now)[i], b = (*was)[i];
        const int tags_changed = (a.id != b.id) + (a.enh != b.enh) + (a.inh != b.inh);
        ASSERT_LE(tags_changed, 1) << "a protein mutation redraws one tag";
        proteins_changed += tags_changed;
      }
    coefficients_changed += (g.beta != start.beta) + (g.delta != start.delta);
  }
  const double expected_proteins = n * protein_changes;
  const double se_proteins = std::sqrt(n * protein_changes * (1 - protein_changes) / draws);
  EXPECT_NEAR(proteins_changed / draws, expected_proteins, 5 * se_proteins);
  const double se_coefficients = std::sqrt(2 * rate * (1 - rate) / draws);
  EXPECT_NEAR(coefficients_changed / draws, 2 * rate, 5 * se_coefficients);
}

TEST(Mutation, IsAPureFunctionOfTheStream) {
  const Genome start = genome_with_regulatory(4);
  for (const Preset preset : {Preset::paper, Preset::original_2016}) {
    const EvolutionParams params = evo_params(preset).evolution;
    for (std::uint64_t key = 0; key < 200; ++key) {
      Genome a = start, b = start;
      RandomStream ra(1, Purpose::test, key), rb(1, Purpose::test, key);
      EXPECT_EQ(mutate(a, params, ra), mutate(b, params, rb));
      EXPECT_EQ(a, b);
      EXPECT_EQ(ra, rb);
    }
  }
}

}  // namespace
}  // namespace benthic
