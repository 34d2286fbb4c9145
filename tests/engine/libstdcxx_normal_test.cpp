// The 2016 program's noise written out (engine/core/libstdcxx_normal.hpp) against libstdc++'s own
// distributions, bit for bit: the program was built with GCC, and this test is too.
#include "engine/core/libstdcxx_normal.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "engine/world/cell_noise.hpp"

namespace benthic {
namespace {

TEST(LibstdcxxNormal, CanonicalDoubleIsGenerateCanonicalOfLibstdcxx) {
  for (std::uint32_t seed : {0u, 1u, 423u, 4294967295u}) {
    std::mt19937 ours(seed), theirs(seed);
    for (int i = 0; i < 20000; ++i) {
      const double a = canonical<double>(ours);
      const double b = std::generate_canonical<double, 53>(theirs);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << i;
    }
  }
}

TEST(LibstdcxxNormal, PolarDoubleIsNormalDistributionOfLibstdcxxCacheIncluded) {
  const double dt = 1.0 / 150.0;
  for (std::uint32_t seed : {0u, 7u, 1000u}) {
    std::mt19937 ours(seed), theirs(seed);
    PolarNormal<double> normal;
    std::normal_distribution<double> library(0.35 * dt, 0.35 * dt * 0.5);
    for (int i = 0; i < 20000; ++i) {
      const double a = normal(ours, 0.35 * dt, 0.175 * dt);
      const double b = library(theirs);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << i;
    }
    EXPECT_EQ(ours, theirs);  // the same number of generator outputs consumed
  }
}

TEST(LibstdcxxNormal, PolarFloatIsNormalDistributionOfLibstdcxx) {
  for (std::uint32_t seed : {0u, 3u, 99u}) {
    std::mt19937 ours(seed), theirs(seed);
    for (int i = 0; i < 5000; ++i) {
      // A fresh distribution for every three draws, as the 2016 random axes had.
      PolarNormal<float> normal;
      std::normal_distribution<float> library(0.0f, 1.0f);
      for (int k = 0; k < 3; ++k) {
        const float a = normal(ours, 0.0f, 1.0f);
        const float b = library(theirs);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(a), std::bit_cast<std::uint32_t>(b)) << i;
      }
    }
    EXPECT_EQ(ours, theirs);
  }
}

TEST(BirthPositionSeed, IsTheTruncatedProductPlusTheNoiseSeedModulo2To32) {
  EXPECT_EQ(birth_position_seed(Vec3(0, -60, 0), 0), 0u);      // the 2016 seed cell
  EXPECT_EQ(birth_position_seed(Vec3(2.5, 3.0, 0.9), 0), 8u);  // 8.4 toward zero
  EXPECT_EQ(birth_position_seed(Vec3(2.5, -3.0, -0.9), 0), static_cast<std::uint32_t>(-8));
  EXPECT_EQ(birth_position_seed(Vec3(2.5, -3.0, -0.9), 10), 2u);
  EXPECT_EQ(birth_position_seed(Vec3(1e6, 1e6, 0), 0), 0x80000000u);  // out of int range
}

TEST(CellNoise, BirthPositionDrawsAreTheLibraryDrawsOfTheSeededGenerator) {
  NoiseOrigin origin;
  origin.keying = NoiseKeying::birth_position;
  origin.noise_seed = 5;
  CellNoise noise = CellNoise::daughter(origin, CellId{3}, Vec3(10.2, -7.0, 3.0));
  std::mt19937 gen(birth_position_seed(Vec3(10.2, -7.0, 3.0), 5));
  std::normal_distribution<double> growth(0.5, 0.25);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(noise.growth(0.5, 0.25), growth(gen));
  // A random axis: a fresh float distribution, three draws in order, normalised.
  std::normal_distribution<float> axis(0.0f, 1.0f);
  const double x = axis(gen), y = axis(gen), z = axis(gen);
  const Vec3 expected = Vec3(x, y, z).normalized();
  EXPECT_EQ(noise.random_axis(), expected);
  // The mother's growth distribution keeps its cached value across the axis draws.
  EXPECT_EQ(noise.growth(0.5, 0.25), growth(gen));
}

TEST(CellNoise, GenomeKeyingDependsOnTheGenomeAndTheNoiseSeed) {
  NoiseOrigin a;
  a.keying = NoiseKeying::genome;
  a.world_seed = 1000, a.genome_hash = 17;
  NoiseOrigin b = a, c = a;
  b.genome_hash = 18;
  c.noise_seed = 1;
  CellNoise na = CellNoise::seed_cell(a, CellId{0}), nb = CellNoise::seed_cell(b, CellId{0}),
            nc = CellNoise::seed_cell(c, CellId{0}), again = CellNoise::seed_cell(a, CellId{0});
  const double va = na.growth(0, 1);
  EXPECT_NE(va, nb.growth(0, 1));
  EXPECT_NE(va, nc.growth(0, 1));
  EXPECT_EQ(va, again.growth(0, 1));
}

// world.noise_seed_scope = seed_cell: the seed cell is reseeded, a daughter keeps the seed of
// her birth position alone, as the 2016 program was reseeded for reseeded_outcomes.csv.
TEST(CellNoise, SeedCellScopeReseedsTheSeedCellOnly) {
  NoiseOrigin every;
  every.keying = NoiseKeying::birth_position;
  every.noise_seed = 5;
  NoiseOrigin only_seed = every;
  only_seed.noise_seed_scope = NoiseSeedScope::seed_cell;
  const Vec3 birth(10.2, -7.0, 3.0);
  std::mt19937 seed_generator(5), unshifted(birth_position_seed(birth, 0)),
      shifted(birth_position_seed(birth, 5));
  std::normal_distribution<double> a(0.5, 0.25), b(0.5, 0.25), c(0.5, 0.25);
  CellNoise seed = CellNoise::seed_cell(only_seed, CellId{0});
  EXPECT_EQ(seed.growth(0.5, 0.25), a(seed_generator));
  CellNoise daughter = CellNoise::daughter(only_seed, CellId{3}, birth);
  EXPECT_EQ(daughter.growth(0.5, 0.25), b(unshifted));
  CellNoise every_daughter = CellNoise::daughter(every, CellId{3}, birth);
  EXPECT_EQ(every_daughter.growth(0.5, 0.25), c(shifted));
}

}  // namespace
}  // namespace benthic
