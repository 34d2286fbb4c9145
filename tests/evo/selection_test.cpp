// Tournament selection (SPEC.md §7): contestants drawn uniformly with replacement, the best wins.
#include "evo/selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace benthic {
namespace {

// Chi-square statistic of observed counts against probabilities.
double chi_square(const std::vector<double>& counts, const std::vector<double>& probabilities,
                  double draws) {
  double chi2 = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double expected = draws * probabilities[i];
    chi2 += (counts[i] - expected) * (counts[i] - expected) / expected;
  }
  return chi2;
}

constexpr double kChiSquare9DofP001 = 27.88;

TEST(Tournament, OfThreeSelectsTheIthBestWithTheAnalyticProbability) {
  // Values in a scrambled order so that rank and index differ; rank 1 is the best.
  const std::vector<double> values{3.5, 9.0, 0.5, 7.25, 1.0, 8.0, 2.0, 6.0, 4.0, 5.0};
  const int n = static_cast<int>(values.size()), size = 3, draws = 300000;
  std::vector<int> rank_of(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    int better = 0;
    for (double v : values) better += v > values[i];
    rank_of[i] = better + 1;
  }
  std::vector<double> counts(values.size(), 0.0), probabilities(values.size());
  for (int i = 1; i <= n; ++i)
    probabilities[static_cast<std::size_t>(i - 1)] =
        (std::pow(n - i + 1, size) - std::pow(n - i, size)) / std::pow(n, size);
  RandomStream rng(1, Purpose::test);
  for (int d = 0; d < draws; ++d)
    counts[static_cast<std::size_t>(rank_of[tournament(values, size, rng)] - 1)] += 1;
  EXPECT_LT(chi_square(counts, probabilities, draws), kChiSquare9DofP001);
  // The best of ten wins a tournament of three with probability 0.271.
  EXPECT_NEAR(counts[0] / draws, 0.271, 0.005);
}

TEST(Tournament, OfOneIsUniform) {
  const std::vector<double> values{5, 4, 3, 2, 1, 0, 9, 8, 7, 6};
  const int draws = 100000;
  std::vector<double> counts(values.size(), 0.0);
  RandomStream rng(2, Purpose::test);
  for (int d = 0; d < draws; ++d) counts[tournament(values, 1, rng)] += 1;
  EXPECT_LT(chi_square(counts, std::vector<double>(values.size(), 0.1), draws), kChiSquare9DofP001);
}

TEST(Tournament, EqualValuesAreWonUniformly) {
  // All equal: the first contestant drawn keeps its place (SPEC 8, the 2016 rule), so every
  // index wins with probability 1/n, the elite (index 0) no more often than the others.
  const std::vector<double> values(10, 1.0);
  const int draws = 300000;
  std::vector<double> counts(values.size(), 0.0);
  RandomStream rng(3, Purpose::test);
  for (int d = 0; d < draws; ++d) counts[tournament(values, 3, rng)] += 1;
  EXPECT_LT(chi_square(counts, std::vector<double>(values.size(), 0.1), draws), kChiSquare9DofP001);
}

TEST(Tournament, ATieKeepsTheFirstContestantDrawn) {
  // Replaying the stream's draws: the winner is the first drawn of the best value.
  const std::vector<double> values{2.0, 5.0, 5.0, 1.0, 5.0, 3.0};
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    RandomStream rng(seed, Purpose::test), replay(seed, Purpose::test);
    const std::size_t winner = tournament(values, 4, rng);
    std::size_t expected = replay.below(values.size());
    for (int k = 1; k < 4; ++k) {
      const std::size_t c = replay.below(values.size());
      if (values[c] > values[expected]) expected = c;
    }
    EXPECT_EQ(winner, expected);
  }
}

TEST(Tournament, ANaNNeverBeatsANumber) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values{nan, -5.0, nan, nan};
  RandomStream rng(4, Purpose::test);
  for (int d = 0; d < 100; ++d) EXPECT_EQ(tournament(values, 60, rng), 1u);
}

TEST(Tournament, IsAPureFunctionOfTheStream) {
  const std::vector<double> values{1, 2, 3, 4, 5, 6, 7};
  RandomStream a(9, Purpose::test, 4), b(9, Purpose::test, 4);
  for (int d = 0; d < 1000; ++d) EXPECT_EQ(tournament(values, 3, a), tournament(values, 3, b));
}

TEST(Tournament, RejectsAnEmptyPopulationAndASizeBelowOne) {
  RandomStream rng(5, Purpose::test);
  const std::vector<double> none, some{1.0};
  EXPECT_THROW(tournament(none, 3, rng), std::invalid_argument);
  EXPECT_THROW(tournament(some, 0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace benthic
