// Novelty search (SPEC.md §7): novelty equals a brute-force k-nearest-neighbour mean, with and
// without the individual as its own neighbour, and the archive takes exactly the individuals
// above the threshold and never forgets one.
#include "evo/novelty.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/random.hpp"
#include "engine/core/same_bits.hpp"
#include "evo/descriptor_distance.hpp"
#include "tests/evo/descriptor_samples.hpp"

namespace benthic {
namespace {

using Descriptors = std::vector<std::vector<double>>;

std::vector<std::span<const double>> views(const Descriptors& descriptors) {
  return {descriptors.begin(), descriptors.end()};
}

Descriptors random_descriptors(std::size_t count, std::size_t dimension, std::uint64_t seed) {
  RandomStream rng(seed, Purpose::test);
  Descriptors d(count, std::vector<double>(dimension));
  for (auto& row : d)
    for (double& v : row) v = rng.uniform(-5.0, 5.0);
  return d;
}

NoveltyArchive archive_of(const Descriptors& descriptors) {
  NoveltyArchive archive;
  for (std::size_t i = 0; i < descriptors.size(); ++i)
    archive.add(descriptors[i], GenomeId{1000 + i}, 0);
  return archive;
}

// The definition, computed the obvious way.
std::vector<double> brute_force_novelty(const Descriptors& archive, const Descriptors& population,
                                        int k, bool self_neighbour) {
  auto distance = [](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s);
  };
  std::vector<double> novelty;
  for (std::size_t i = 0; i < population.size(); ++i) {
    std::vector<double> d;
    for (const auto& entry : archive) d.push_back(distance(population[i], entry));
    for (std::size_t j = 0; j < population.size(); ++j)
      if (j != i || self_neighbour) d.push_back(distance(population[i], population[j]));
    std::sort(d.begin(), d.end());
    const std::size_t count = std::min(d.size(), static_cast<std::size_t>(k));
    double sum = 0;
    for (std::size_t j = 0; j < count; ++j) sum += d[j];
    novelty.push_back(count == 0 ? 0.0 : sum / static_cast<double>(count));
  }
  return novelty;
}

void expect_matches_brute_force(std::size_t archived, std::size_t population, std::size_t dimension,
                                int k) {
  const Descriptors a = random_descriptors(archived, dimension, 1 + archived);
  const Descriptors p = random_descriptors(population, dimension, 2 + population);
  const NoveltyArchive archive = archive_of(a);
  for (const bool self : {false, true}) {
    const std::vector<double> fast = novelty_scores(archive, views(p), k, self);
    const std::vector<double> slow = brute_force_novelty(a, p, k, self);
    ASSERT_EQ(fast.size(), slow.size());
    for (std::size_t i = 0; i < fast.size(); ++i)
      EXPECT_NEAR(fast[i], slow[i], 1e-12 * slow[i]) << "individual " << i << " self " << self;
  }
}

TEST(Novelty, EqualsTheBruteForceMeanOfTheKNearestDistances) {
  expect_matches_brute_force(37, 23, 7, 5);
  expect_matches_brute_force(0, 30, 3, 15);
  expect_matches_brute_force(120, 1, 10, 15);
}

TEST(Novelty, EqualsTheBruteForceForLargeDescriptorsAndSeveralScoringBlocks) {
  // 2003 dimensions exercise the four-way sum's tail; 41 individuals span three blocks.
  expect_matches_brute_force(60, 41, 2003, 15);
}

// Every squared distance in full (the same four-way sums), the k smallest in increasing order:
// what the scoring computed before it stopped distances early. Must agree to the bit.
std::vector<double> novelty_from_every_distance(const Descriptors& archive,
                                                const Descriptors& population, int k,
                                                bool self_neighbour) {
  std::vector<double> novelty;
  for (std::size_t i = 0; i < population.size(); ++i) {
    std::vector<double> squared;
    const std::size_t n = population[i].size();
    for (const auto& entry : archive)
      squared.push_back(squared_distance(population[i].data(), entry.data(), n));
    for (std::size_t j = 0; j < population.size(); ++j)
      if (j != i || self_neighbour)
        squared.push_back(j == i ? 0.0
                                 : squared_distance(population[std::min(i, j)].data(),
                                                    population[std::max(i, j)].data(), n));
    std::sort(squared.begin(), squared.end());
    const std::size_t count = std::min(squared.size(), static_cast<std::size_t>(std::max(0, k)));
    double sum = 0;
    for (std::size_t j = 0; j < count; ++j) sum += std::sqrt(squared[j]);
    novelty.push_back(count == 0 ? 0.0 : sum / static_cast<double>(count));
  }
  return novelty;
}

void expect_bits_of_every_distance(const Descriptors& a, const Descriptors& p, int k) {
  const NoveltyArchive archive = archive_of(a);
  for (const bool self : {false, true}) {
    const std::vector<double> scored = novelty_scores(archive, views(p), k, self);
    const std::vector<double> full = novelty_from_every_distance(a, p, k, self);
    ASSERT_EQ(scored.size(), full.size());
    for (std::size_t i = 0; i < scored.size(); ++i)
      EXPECT_TRUE(same_bits(scored[i], full[i]))
          << "individual " << i << " self " << self << ": " << scored[i] << " vs " << full[i];
  }
}

TEST(Novelty, StoppingDistancesEarlyGivesTheBitsOfEveryDistanceInFull) {
  for (const int k : {0, 1, 3, 15, 200}) {
    expect_bits_of_every_distance(image_descriptors(300, 11), image_descriptors(40, 12), k);
    expect_bits_of_every_distance(random_descriptors(90, 2003, 13),
                                  random_descriptors(20, 2003, 14), k);
    expect_bits_of_every_distance(random_descriptors(90, 3, 15), random_descriptors(20, 3, 16), k);
  }
  // Duplicates everywhere: every candidate ties with many others.
  const Descriptors same(50, image_descriptors(1, 17)[0]);
  expect_bits_of_every_distance(same, Descriptors(10, same[0]), 15);
}

TEST(DescriptorDistance, StopsOnlyWhenTheDistanceExceedsTheBound) {
  const Descriptors d = random_descriptors(2, 2000, 18);
  const double full = squared_distance(d[0].data(), d[1].data(), 2000);
  ASSERT_GT(full, 0.0);
  // At the bound, or above it: the distance itself, to the bit.
  EXPECT_TRUE(same_bits(squared_distance_within(d[0].data(), d[1].data(), 2000, full), full));
  EXPECT_TRUE(same_bits(squared_distance_within(d[0].data(), d[1].data(), 2000, 2 * full), full));
  // Far below it: stopped (the partial sum of the first 1,984 values already exceeds it).
  EXPECT_EQ(squared_distance_within(d[0].data(), d[1].data(), 2000, full / 2),
            std::numeric_limits<double>::infinity());
}

TEST(Novelty, OneDimensionalExampleByHand) {
  const Descriptors p{{0.0}, {1.0}, {3.0}, {6.0}};
  const NoveltyArchive empty;
  // Not its own neighbour: the two nearest others.
  EXPECT_EQ(novelty_scores(empty, views(p), 2, false), (std::vector<double>{2.0, 1.5, 2.5, 4.0}));
  // Its own neighbour at distance 0, then the nearest other.
  EXPECT_EQ(novelty_scores(empty, views(p), 2, true), (std::vector<double>{0.5, 0.5, 1.0, 1.5}));
  // The archive's entries are neighbours like the population's members.
  const NoveltyArchive archive = archive_of({{5.5}, {-0.5}});
  EXPECT_EQ(novelty_scores(archive, views(p), 2, false),
            (std::vector<double>{0.75, 1.25, 2.25, 1.75}));
}

TEST(Novelty, WithFewerCandidatesThanKTheMeanIsOverAllOfThem) {
  const Descriptors p{{0.0, 0.0}, {3.0, 4.0}, {0.0, 8.0}};
  const NoveltyArchive empty;
  const std::vector<double> n = novelty_scores(empty, views(p), 15, false);
  EXPECT_DOUBLE_EQ(n[0], (5.0 + 8.0) / 2);
  EXPECT_DOUBLE_EQ(n[1], (5.0 + 5.0) / 2);
  EXPECT_DOUBLE_EQ(n[2], (8.0 + 5.0) / 2);
  // A lone individual with no archive has no neighbour at all.
  EXPECT_EQ(novelty_scores(empty, views(Descriptors{{1.0, 2.0}}), 15, false),
            std::vector<double>{0.0});
  EXPECT_TRUE(novelty_scores(empty, {}, 15, false).empty());
}

TEST(Novelty, DoesNotDependOnThePopulationsOrderBitForBit) {
  const Descriptors a = random_descriptors(50, 40, 5);
  Descriptors p = random_descriptors(30, 40, 6);
  const NoveltyArchive archive = archive_of(a);
  const std::vector<double> before = novelty_scores(archive, views(p), 15, false);
  std::reverse(p.begin(), p.end());
  std::vector<double> after = novelty_scores(archive, views(p), 15, false);
  std::reverse(after.begin(), after.end());
  EXPECT_EQ(before, after);
}

TEST(Novelty, RejectsDescriptorsOfAnotherDimension) {
  const NoveltyArchive archive = archive_of({{1.0, 2.0}});
  EXPECT_THROW(novelty_scores(archive, views(Descriptors{{1.0, 2.0, 3.0}}), 3, false),
               std::invalid_argument);
  EXPECT_THROW(novelty_scores(NoveltyArchive{}, views(Descriptors{{1.0}, {1.0, 2.0}}), 3, false),
               std::invalid_argument);
  NoveltyArchive growing = archive;
  EXPECT_THROW(growing.add(std::vector<double>{1.0}, GenomeId{1}, 0), std::invalid_argument);
}

TEST(NoveltyArchive, StoresEntriesInOrderWithTheirGenomeAndGeneration) {
  NoveltyArchive archive;
  EXPECT_EQ(archive.dimension(), 0u);
  archive.add(std::vector<double>{1.0, 2.0}, GenomeId{7}, 3);
  archive.add(std::vector<double>{4.0, 5.0}, GenomeId{9}, 4);
  ASSERT_EQ(archive.size(), 2u);
  EXPECT_EQ(archive.dimension(), 2u);
  const ArchiveEntry second = archive.entry(1);
  EXPECT_EQ(std::vector<double>(second.descriptor.begin(), second.descriptor.end()),
            (std::vector<double>{4.0, 5.0}));
  EXPECT_EQ(second.genome, GenomeId{9});
  EXPECT_EQ(second.generation, 4);
}

TEST(NoveltyArchive, GrowsByBlocksThatNeverMoveSoItsMemoryIsItsSize) {
  NoveltyArchive archive;
  const std::size_t dimension = 2000;  // Nm2's
  std::vector<double> descriptor(dimension);
  archive.add(descriptor, GenomeId{1}, 0);
  const double* first = archive.entry(0).descriptor.data();
  for (std::size_t i = 1; i < 5 * kArchiveBlockEntries + 3; ++i) {
    descriptor[0] = static_cast<double>(i);
    archive.add(descriptor, GenomeId{i + 1}, 0);
    EXPECT_LE(archive.reserved_values(), (archive.size() + kArchiveBlockEntries) * dimension);
  }
  EXPECT_EQ(archive.entry(0).descriptor.data(), first);  // spans stay valid as it grows
  for (std::size_t i = 0; i < archive.size(); ++i)
    ASSERT_EQ(archive.entry(i).descriptor[0], static_cast<double>(i));
  EXPECT_THROW(archive.entry(archive.size()), std::out_of_range);
}

Individual with_descriptor(std::uint64_t id, std::vector<double> descriptor) {
  Individual individual;
  individual.id = GenomeId{id};
  individual.evaluation.descriptor = std::move(descriptor);
  return individual;
}

TEST(NoveltyArchive, TakesExactlyTheIndividualsAboveTheThresholdAndNeverDropsOne) {
  NoveltyParams params;
  params.k = 1;
  params.nm1_threshold = 1.0;
  const Condition condition = parse_condition("nm1", params);
  NoveltyArchive archive;

  // Generation 0, k = 1: novelty is the distance to the nearest other: 0.5, 0.5, 1.0, 2.0.
  std::vector<Individual> population{with_descriptor(1, {0.0}), with_descriptor(2, {0.5}),
                                     with_descriptor(3, {1.5}), with_descriptor(4, {3.5})};
  EXPECT_EQ(score_novelty(population, archive, condition, params, 0), 1u);
  EXPECT_EQ(population[2].novelty, 1.0);  // equal to the threshold: not novel enough
  EXPECT_EQ(population[3].novelty, 2.0);
  ASSERT_EQ(archive.size(), 1u);
  EXPECT_EQ(archive.entry(0).genome, GenomeId{4});
  EXPECT_EQ(archive.entry(0).generation, 0);

  // Generation 1 is scored against the archive before the archive takes its novel members.
  std::vector<Individual> next{with_descriptor(5, {3.5}), with_descriptor(6, {10.0}),
                               with_descriptor(7, {-4.0})};
  EXPECT_EQ(score_novelty(next, archive, condition, params, 1), 2u);
  EXPECT_EQ(next[0].novelty, 0.0);  // on the archived behaviour
  EXPECT_EQ(next[1].novelty, 6.5);
  EXPECT_EQ(next[2].novelty, 7.5);
  ASSERT_EQ(archive.size(), 3u);
  EXPECT_EQ(archive.entry(0).genome, GenomeId{4});
  EXPECT_EQ(archive.entry(1).genome, GenomeId{6});
  EXPECT_EQ(archive.entry(2).genome, GenomeId{7});
  EXPECT_EQ(archive.entry(2).generation, 1);
}

TEST(NoveltyArchive, ASurvivalOnlyConditionScoresNothing) {
  const NoveltyParams params;
  const Condition survival = parse_condition("survival", params);
  NoveltyArchive archive;
  std::vector<Individual> population{with_descriptor(1, {0.0}), with_descriptor(2, {50.0})};
  EXPECT_EQ(score_novelty(population, archive, survival, params, 0), 0u);
  EXPECT_TRUE(archive.empty());
  EXPECT_EQ(population[1].novelty, 0.0);
}

}  // namespace
}  // namespace benthic
