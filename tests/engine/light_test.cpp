// Light with shadows (SPEC §2.3): who is lit, how much, ties, partial shadows, and agreement of
// the dense and the sparse depth buffers with a direct reference on random organisms.
#include "engine/world/light.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace benthic {
namespace {

// The rule of SPEC §2.3 written as directly as possible, with a map of columns.
std::vector<double> reference_light(const LightParams& params, const std::vector<Vec3>& positions,
                                    const std::vector<double>& radii) {
  std::map<std::pair<long, long>, std::size_t> highest;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    if (!(p.y() > params.lit_above)) continue;
    for (long x = static_cast<long>(std::floor((p.x() - radii[i]) / params.column));
         x < static_cast<long>(std::ceil((p.x() + radii[i]) / params.column)); ++x)
      for (long z = static_cast<long>(std::floor((p.z() - radii[i]) / params.column));
           z < static_cast<long>(std::ceil((p.z() + radii[i]) / params.column)); ++z) {
        auto [it, inserted] = highest.try_emplace({x, z}, i);
        if (!inserted && positions[it->second].y() < p.y()) it->second = i;
      }
  }
  std::vector<double> sensed(positions.size(), 0.0);
  for (const auto& [column, cell] : highest)
    sensed[cell] = params.intensity * std::min(1.0, positions[cell].y() / params.full_height);
  return sensed;
}

struct Lighting {
  LightParams params;
  LightScratch scratch;

  std::vector<double> operator()(const std::vector<Vec3>& positions,
                                 const std::vector<double>& radii) {
    std::vector<double> sensed(positions.size(), -7.0);  // garbage the pass must overwrite
    sense_light(params, positions, radii, sensed, scratch);
    return sensed;
  }
  std::vector<double> operator()(const std::vector<Vec3>& positions) {
    return (*this)(positions, std::vector<double>(positions.size(), 40.0));
  }
};

TEST(Light, IntensityGrowsWithHeightUpToFullHeight) {
  Lighting light;
  // Far apart, so that no cell shades another.
  const auto sensed = light({{0, 60, 0}, {1000, 200, 0}, {2000, 400, 0}, {3000, 900, 0}});
  EXPECT_DOUBLE_EQ(sensed[0], 60.0 / 400.0);
  EXPECT_DOUBLE_EQ(sensed[1], 0.5);
  EXPECT_DOUBLE_EQ(sensed[2], 1.0);
  EXPECT_DOUBLE_EQ(sensed[3], 1.0);
}

TEST(Light, NothingAtOrBelowTheLitBand) {
  Lighting light;
  const auto sensed =
      light({{0, 50, 0}, {1000, 49, 0}, {2000, -100, 0}, {3000, std::nextafter(50.0, 99.0), 0}});
  EXPECT_EQ(sensed[0], 0.0);
  EXPECT_EQ(sensed[1], 0.0);
  EXPECT_EQ(sensed[2], 0.0);
  EXPECT_GT(sensed[3], 0.0);
}

TEST(Light, ACellDirectlyUnderAnotherGetsNothing) {
  Lighting light;
  const auto sensed = light({{5, 100, 5}, {5, 300, 5}});
  EXPECT_EQ(sensed[0], 0.0);
  EXPECT_DOUBLE_EQ(sensed[1], 0.75);
}

TEST(Light, ACellBelowTheBandCastsNoShadow) {
  Lighting light;
  light.params.lit_above = 150.0;
  // The upper cell is not above lit_above: the two are simply both outside the game.
  const auto sensed = light({{0, 100, 0}, {0, 140, 0}, {0, 160, 1000}});
  EXPECT_EQ(sensed[0], 0.0);
  EXPECT_EQ(sensed[1], 0.0);
  EXPECT_DOUBLE_EQ(sensed[2], 160.0 / 400.0);
}

TEST(Light, EqualHeightsGoToTheEarlierCell) {
  Lighting light;
  const auto sensed = light({{0, 200, 0}, {0, 200, 0}, {0, 200, 0}});
  EXPECT_DOUBLE_EQ(sensed[0], 0.5);
  EXPECT_EQ(sensed[1], 0.0);
  EXPECT_EQ(sensed[2], 0.0);
}

TEST(Light, APartlyShadowedCellHighestInOneColumnIsLit) {
  // Columns of width 40: the low cell at x = 40 covers columns 0 and 1, the high cell at x = 0
  // covers -1 and 0. The low cell keeps column 1 and senses the full light for its height.
  Lighting light;
  const auto sensed = light({{0, 300, 0}, {40, 100, 0}});
  EXPECT_DOUBLE_EQ(sensed[0], 0.75);
  EXPECT_DOUBLE_EQ(sensed[1], 0.25);
}

TEST(Light, AFullyCoveredCellIsDark) {
  // The low cell covers columns 0..1 in x and z; four higher cells cover them all.
  Lighting light;
  const auto sensed =
      light({{40, 100, 40}, {0, 200, 0}, {80, 200, 0}, {0, 200, 80}, {80, 200, 80}});
  EXPECT_EQ(sensed[0], 0.0);
  for (int i = 1; i < 5; ++i) EXPECT_DOUBLE_EQ(sensed[static_cast<std::size_t>(i)], 0.5);
}

TEST(Light, ColumnsAreHalfOpen) {
  // x in [0, 80) covers columns 0 and 1 exactly; a cell whose square starts at 80 does not meet
  // them, one that starts just before does.
  Lighting light;
  const std::vector<double> radii{40.0, 40.0};
  EXPECT_GT(light({{40, 100, 0}, {120, 300, 0}}, radii)[0], 0.0);
  // The cell at x = 119.9 covers column 1 too, and at z = 0 both cover z columns -1, 0.
  EXPECT_GT(light({{40, 100, 0}, {119.9, 300, 0}}, radii)[0], 0.0);  // column 0 is left
  const std::vector<double> three{40.0, 40.0, 40.0};
  EXPECT_EQ(light({{40, 100, 0}, {119.9, 300, 0}, {0, 300, 0}}, three)[0], 0.0);
  EXPECT_GT(light({{40, 100, 0}, {120, 300, 0}, {0, 300, 0}}, three)[0], 0.0);  // column 1 left
}

TEST(Light, TheDynamicRadiusWidensTheFootprint) {
  // With R_d = 80 the low cell at x = 40 covers columns -1..2 and outlives the two 40-radius
  // cells above it, which cover -1..1.
  Lighting light;
  const std::vector<Vec3> cells{{40, 100, 0}, {0, 300, 0}, {40, 300, 0}};
  EXPECT_EQ(light(cells, {40.0, 40.0, 40.0})[0], 0.0);
  EXPECT_GT(light(cells, {80.0, 40.0, 40.0})[0], 0.0);
}

TEST(Light, NoCellsNoWork) {
  Lighting light;
  EXPECT_TRUE(light(std::vector<Vec3>{}).empty());
  EXPECT_EQ(light({{0, -80, 0}})[0], 0.0);
}

std::vector<Vec3> random_organism(std::mt19937& rng, int cells, double spread, double far_jump) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec3> positions;
  for (int i = 0; i < cells; ++i) {
    Vec3 p{spread * unit(rng), 50.0 + 300.0 * (unit(rng) + 1.0) - 60.0, spread * unit(rng)};
    if (i % 7 == 0) p.y() = std::round(p.y() / 40.0) * 40.0;  // equal heights: ties
    if (i % 11 == 0) p.x() += far_jump;                       // a far group
    positions.push_back(p);
  }
  return positions;
}

TEST(Light, DenseAndSparseBuffersMatchTheDirectRule) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(40.0, 80.0);
  Lighting light;                       // one scratch for every call: reuse must not leak state
  for (double far_jump : {0.0, 1e6}) {  // 1e6 forces the sparse path
    for (int trial = 0; trial < 20; ++trial) {
      const std::vector<Vec3> positions = random_organism(rng, 300, 400.0, far_jump);
      std::vector<double> radii(positions.size());
      for (double& r : radii) r = radius(rng);
      const auto expected = reference_light(light.params, positions, radii);
      const auto sensed = light(positions, radii);
      int lit = 0;
      for (std::size_t i = 0; i < positions.size(); ++i) {
        ASSERT_EQ(sensed[i], expected[i]) << "cell " << i << " far_jump " << far_jump;
        lit += sensed[i] > 0.0;
      }
      EXPECT_GT(lit, 10);
      EXPECT_LT(lit, 290);
    }
  }
}

}  // namespace
}  // namespace benthic
