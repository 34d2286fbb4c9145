// GRNEAT crossover by protein alignment (SPEC.md §7): fixed slots from either parent with
// probability 1/2, pairs only below the threshold, unpaired proteins kept as the rule says, and
// the regulatory cap.
#include "evo/crossover.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "evo/initial_genome.hpp"

namespace benthic {
namespace {

EvolutionParams preset_params(Preset preset) {
  return evo_params(preset).evolution;
}

Genome random_genome(int regulatory, std::uint64_t seed) {
  EvolutionParams params;
  params.initial_regulatory = regulatory;
  RandomStream rng(seed, Purpose::test);
  return initial_genome(9, params, rng);
}

bool contains(const std::vector<Protein>& list, const Protein& p) {
  return std::find(list.begin(), list.end(), p) != list.end();
}

std::vector<Protein> sorted(std::vector<Protein> list) {
  std::sort(list.begin(), list.end(), [](const Protein& a, const Protein& b) {
    return std::tie(a.id, a.enh, a.inh) < std::tie(b.id, b.enh, b.inh);
  });
  return list;
}

// Two parents whose regulatory proteins are all far apart under both rules: parent 1's have low
// ids and enh/inh 0, parent 2's high ids and enh/inh 32.
std::pair<Genome, Genome> unalignable_parents(int regulatory1, int regulatory2) {
  Genome a = random_genome(0, 1), b = random_genome(0, 2);
  for (int i = 0; i < regulatory1; ++i) a.regulatory.push_back({i % 11, i % 5, 0});
  for (int i = 0; i < regulatory2; ++i) b.regulatory.push_back({32 - i % 11, 32, 32});
  return {a, b};
}

TEST(Crossover, ProteinDistanceFollowsEachRule) {
  const Protein origin{0, 0, 0};
  EXPECT_DOUBLE_EQ(protein_distance(AlignmentRule::paper, origin, {32, 0, 0}), 0.75);
  EXPECT_DOUBLE_EQ(protein_distance(AlignmentRule::paper, origin, {0, 32, 0}), 0.125);
  EXPECT_DOUBLE_EQ(protein_distance(AlignmentRule::paper, origin, {32, 32, 32}), 1.0);
  EXPECT_DOUBLE_EQ(protein_distance(AlignmentRule::paper, {4, 8, 2}, {1, 10, 7}),
                   (0.75 * 3 + 0.125 * 2 + 0.125 * 5) / 32);
  EXPECT_DOUBLE_EQ(protein_distance(AlignmentRule::original_2016, origin, {32, 32, 32}), 1.0);
  EXPECT_DOUBLE_EQ(protein_distance(AlignmentRule::original_2016, origin, {32, 0, 0}),
                   1.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(protein_distance(AlignmentRule::original_2016, {4, 8, 2}, {1, 10, 7}),
                   std::sqrt(9.0 + 4 + 25) / (std::sqrt(3.0) * 32));
}

TEST(Crossover, InputsOutputsAndCoefficientsComeFromEitherParentWithProbabilityHalf) {
  for (const Preset preset : {Preset::paper, Preset::original_2016}) {
    const EvolutionParams params = preset_params(preset);
    Genome a = random_genome(3, 10), b = random_genome(4, 11);
    for (std::size_t i = 0; i < a.inputs.size(); ++i) a.inputs[i] = {static_cast<int>(i), 0, 0};
    for (std::size_t i = 0; i < b.inputs.size(); ++i) b.inputs[i] = {static_cast<int>(i), 32, 32};
    for (std::size_t i = 0; i < a.outputs.size(); ++i) a.outputs[i] = {static_cast<int>(i), 1, 1};
    for (std::size_t i = 0; i < b.outputs.size(); ++i) b.outputs[i] = {static_cast<int>(i), 31, 31};
    a.beta = 0.6, b.beta = 1.9, a.delta = 0.7, b.delta = 1.8;

    const int draws = 4000;
    // Slots: inputs, outputs, beta, delta; count how often each comes from parent 1.
    std::vector<int> from_first(a.inputs.size() + a.outputs.size() + 2, 0);
    RandomStream rng(12, Purpose::test);
    for (int d = 0; d < draws; ++d) {
      const Genome child = crossover(a, b, params, rng);
      ASSERT_EQ(child.inputs.size(), a.inputs.size());
      ASSERT_EQ(child.outputs.size(), a.outputs.size());
      std::size_t slot = 0;
      for (std::size_t i = 0; i < a.inputs.size(); ++i, ++slot) {
        ASSERT_TRUE(child.inputs[i] == a.inputs[i] || child.inputs[i] == b.inputs[i]);
        from_first[slot] += child.inputs[i] == a.inputs[i];
      }
      for (std::size_t i = 0; i < a.outputs.size(); ++i, ++slot) {
        ASSERT_TRUE(child.outputs[i] == a.outputs[i] || child.outputs[i] == b.outputs[i]);
        from_first[slot] += child.outputs[i] == a.outputs[i];
      }
      ASSERT_TRUE(child.beta == a.beta || child.beta == b.beta);
      ASSERT_TRUE(child.delta == a.delta || child.delta == b.delta);
      from_first[slot++] += child.beta == a.beta;
      from_first[slot++] += child.delta == a.delta;
    }
    const double sd = std::sqrt(draws * 0.25);
    for (std::size_t s = 0; s < from_first.size(); ++s)
      EXPECT_NEAR(from_first[s], draws / 2.0, 4.5 * sd) << "slot " << s;
  }
}

// Properties of any alignment: a matching, every pair below the threshold, and no two unpaired
// proteins that could still be aligned (unless the pair limit stopped it).
void expect_valid_alignment(const Genome& a, const Genome& b, const EvolutionParams& params,
                            const std::vector<AlignedPair>& pairs) {
  std::vector<bool> paired1(a.regulatory.size()), paired2(b.regulatory.size());
  for (const AlignedPair& p : pairs) {
    ASSERT_LT(p.first, a.regulatory.size());
    ASSERT_LT(p.second, b.regulatory.size());
    EXPECT_FALSE(paired1[p.first]) << "protein of parent 1 in two pairs";
    EXPECT_FALSE(paired2[p.second]) << "protein of parent 2 in two pairs";
    paired1[p.first] = paired2[p.second] = true;
    EXPECT_LT(protein_distance(params.alignment, a.regulatory[p.first], b.regulatory[p.second]),
              params.alignment_threshold);
  }
  if (params.alignment == AlignmentRule::original_2016 &&
      static_cast<int>(pairs.size()) == params.max_aligned_pairs)
    return;
  for (std::size_t i = 0; i < a.regulatory.size(); ++i)
    for (std::size_t j = 0; j < b.regulatory.size(); ++j)
      if (!paired1[i] && !paired2[j]) {
        EXPECT_GE(protein_distance(params.alignment, a.regulatory[i], b.regulatory[j]),
                  params.alignment_threshold)
            << "unpaired proteins " << i << " and " << j << " are alignable";
      }
}

TEST(Crossover, PaperAlignmentPairsOnlyBelowTheThresholdAndLeavesNothingAlignable) {
  const EvolutionParams params = preset_params(Preset::paper);
  std::size_t total_pairs = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const Genome a = random_genome(20, 2 * seed + 100), b = random_genome(25, 2 * seed + 101);
    RandomStream rng(seed, Purpose::test);
    const std::vector<AlignedPair> pairs = align_regulatory(a, b, params, rng);
    expect_valid_alignment(a, b, params, pairs);
    total_pairs += pairs.size();
  }
  EXPECT_GT(total_pairs, 300u) << "the test genomes should align somewhat";
}

TEST(Crossover, Original2016AlignmentTakesTheClosestPairsFirstUpToTheLimit) {
  EvolutionParams params = preset_params(Preset::original_2016);
  for (const int limit : {50, 4}) {
    params.max_aligned_pairs = limit;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
      const Genome a = random_genome(15, 2 * seed + 500), b = random_genome(12, 2 * seed + 501);
      RandomStream rng(seed, Purpose::test);
      const std::vector<AlignedPair> pairs = align_regulatory(a, b, params, rng);
      expect_valid_alignment(a, b, params, pairs);
      EXPECT_LE(static_cast<int>(pairs.size()), limit);
      for (std::size_t p = 1; p < pairs.size(); ++p)
        EXPECT_LE(protein_distance(params.alignment, a.regulatory[pairs[p - 1].first],
                                   b.regulatory[pairs[p - 1].second]),
                  protein_distance(params.alignment, a.regulatory[pairs[p].first],
                                   b.regulatory[pairs[p].second]));
      // The first pair is the globally closest one.
      if (!pairs.empty()) {
        double closest = 2.0;
        for (const Protein& p : a.regulatory)
          for (const Protein& q : b.regulatory)
            closest = std::min(closest, protein_distance(params.alignment, p, q));
        EXPECT_EQ(protein_distance(params.alignment, a.regulatory[pairs[0].first],
                                   b.regulatory[pairs[0].second]),
                  closest);
      }
    }
  }
}

TEST(Crossover, RegulatoryNameOrderIsTheLexicographicOrderOfTheNames) {
  EXPECT_EQ(regulatory_name_order(12),
            (std::vector<std::size_t>{0, 1, 10, 11, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(regulatory_name_order(3), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_TRUE(regulatory_name_order(0).empty());
}

TEST(Crossover, Original2016TiesGoToTheFirstPairInNameOrder) {
  // Parent 1's r2 and r10 are the same protein, at the same distance from parent 2's only one:
  // the 2016 scan (r0, r1, r10, r11, r2, ...) meets r10 first (SPEC 8).
  const EvolutionParams params = preset_params(Preset::original_2016);
  Genome a = random_genome(0, 7), b = random_genome(0, 8);
  for (int k = 0; k < 12; ++k) a.regulatory.push_back({32, 32, 32});  // far from the partner
  a.regulatory[2] = a.regulatory[10] = Protein{5, 5, 5};
  b.regulatory = {Protein{6, 5, 5}};
  RandomStream rng(1, Purpose::test);
  const std::vector<AlignedPair> pairs = align_regulatory(a, b, params, rng);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], (AlignedPair{10, 0}));
}

TEST(Crossover, Original2016AppendsUnpairedProteinsInNameOrder) {
  // Every protein unpaired and kept (keep probability 1): the child's list is parent 1's in name
  // order, then parent 2's.
  EvolutionParams params = preset_params(Preset::original_2016);
  params.unaligned_keep = 1.0;
  params.alignment_threshold = 0.0;  // nothing aligns
  const Genome a = random_genome(12, 31), b = random_genome(3, 32);
  RandomStream rng(2, Purpose::test);
  const Genome child = crossover(a, b, params, rng);
  std::vector<Protein> expected;
  for (std::size_t i : regulatory_name_order(12)) expected.push_back(a.regulatory[i]);
  for (std::size_t i : regulatory_name_order(3)) expected.push_back(b.regulatory[i]);
  EXPECT_EQ(child.regulatory, expected);
}

TEST(Crossover, PaperKeepsEveryUnalignedProteinAndOneOfEachPair) {
  const EvolutionParams params = preset_params(Preset::paper);
  Genome a = random_genome(0, 20), b = random_genome(0, 21);
  const Protein a1{0, 0, 0}, b1{16, 16, 16}, c1{32, 0, 32};  // parent 1
  const Protein a2{1, 0, 0}, d2{8, 30, 2};                   // parent 2: a2 aligns with a1 only
  a.regulatory = {a1, b1, c1};
  b.regulatory = {a2, d2};
  const int draws = 4000;
  int took_a1 = 0;
  RandomStream rng(22, Purpose::test);
  for (int d = 0; d < draws; ++d) {
    const Genome child = crossover(a, b, params, rng);
    ASSERT_EQ(child.regulatory.size(), 4u);
    EXPECT_TRUE(contains(child.regulatory, b1));
    EXPECT_TRUE(contains(child.regulatory, c1));
    EXPECT_TRUE(contains(child.regulatory, d2));
    ASSERT_NE(contains(child.regulatory, a1), contains(child.regulatory, a2));
    took_a1 += contains(child.regulatory, a1);
  }
  EXPECT_NEAR(took_a1, draws / 2.0, 4.5 * std::sqrt(draws * 0.25));
}

TEST(Crossover, PaperKeepsEveryProteinWithoutAPartnerWithinTheThreshold) {
  const EvolutionParams params = preset_params(Preset::paper);
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const Genome a = random_genome(12, 2 * seed + 900), b = random_genome(14, 2 * seed + 901);
    RandomStream rng(seed, Purpose::test);
    const Genome child = crossover(a, b, params, rng);
    for (const Protein& p : child.regulatory)
      EXPECT_TRUE(contains(a.regulatory, p) || contains(b.regulatory, p));
    EXPECT_GE(child.regulatory.size(), std::max(a.regulatory.size(), b.regulatory.size()));
    auto alone = [&](const Protein& p, const Genome& other) {
      return std::all_of(other.regulatory.begin(), other.regulatory.end(), [&](const Protein& q) {
        return protein_distance(AlignmentRule::paper, p, q) >= params.alignment_threshold;
      });
    };
    for (const Protein& p : a.regulatory)
      EXPECT_TRUE(!alone(p, b) || contains(child.regulatory, p));
    for (const Protein& p : b.regulatory)
      EXPECT_TRUE(!alone(p, a) || contains(child.regulatory, p));
  }
}

TEST(Crossover, PaperCrossoverOfAGenomeWithItselfIsThatGenome) {
  const EvolutionParams params = preset_params(Preset::paper);
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Genome a = random_genome(10, seed + 1300);
    RandomStream rng(seed, Purpose::test);
    const Genome child = crossover(a, a, params, rng);
    EXPECT_EQ(child.inputs, a.inputs);
    EXPECT_EQ(child.outputs, a.outputs);
    EXPECT_EQ(child.beta, a.beta);
    EXPECT_EQ(child.delta, a.delta);
    EXPECT_EQ(sorted(child.regulatory), sorted(a.regulatory));
  }
}

TEST(Crossover, Original2016KeepsEachUnpairedProteinWithProbabilityPoint3) {
  const EvolutionParams params = preset_params(Preset::original_2016);
  const auto [a, b] = unalignable_parents(10, 10);
  const int draws = 4000;
  std::vector<int> kept(20, 0);
  RandomStream rng(30, Purpose::test);
  for (int d = 0; d < draws; ++d) {
    const Genome child = crossover(a, b, params, rng);
    for (const Protein& p : child.regulatory)
      ASSERT_TRUE(contains(a.regulatory, p) || contains(b.regulatory, p));
    for (std::size_t i = 0; i < 10; ++i) {
      kept[i] += contains(child.regulatory, a.regulatory[i]);
      kept[10 + i] += contains(child.regulatory, b.regulatory[i]);
    }
  }
  const double p = params.unaligned_keep, sd = std::sqrt(draws * p * (1 - p));
  for (std::size_t i = 0; i < kept.size(); ++i)
    EXPECT_NEAR(kept[i], draws * p, 4.5 * sd) << "protein " << i;
}

TEST(Crossover, ChildrenRespectTheCapWhateverItsScope) {
  for (const Preset preset : {Preset::paper, Preset::original_2016}) {
    for (const CapScope scope : {CapScope::everywhere, CapScope::crossover_only}) {
      EvolutionParams params = preset_params(preset);
      params.cap_scope = scope;
      params.unaligned_keep = 1.0;  // so that the cap is what limits the child
      const auto [a, b] = unalignable_parents(40, 40);
      RandomStream rng(40, Purpose::test);
      for (int d = 0; d < 200; ++d) {
        const Genome child = crossover(a, b, params, rng);
        EXPECT_EQ(static_cast<int>(child.regulatory.size()), params.regulatory_cap);
      }
    }
  }
}

TEST(Crossover, IsAPureFunctionOfTheStream) {
  for (const Preset preset : {Preset::paper, Preset::original_2016}) {
    const EvolutionParams params = preset_params(preset);
    const Genome a = random_genome(12, 77), b = random_genome(9, 78);
    RandomStream r1(5, Purpose::test, 1), r2(5, Purpose::test, 1);
    EXPECT_EQ(crossover(a, b, params, r1), crossover(a, b, params, r2));
  }
}

TEST(Crossover, RejectsParentsOfDifferentShapes) {
  EvolutionParams params;
  params.initial_regulatory = 1;
  RandomStream rng(1, Purpose::test);
  const Genome nine = initial_genome(9, params, rng), ten = initial_genome(10, params, rng);
  EXPECT_THROW(crossover(nine, ten, params, rng), std::invalid_argument);
}

}  // namespace
}  // namespace benthic
