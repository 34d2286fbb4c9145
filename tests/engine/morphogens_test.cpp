// Morphogens (SPEC §5.5): emitters (exact and binned), intensities and gradients against direct
// computations on small and on 1000-cell organisms, and refreshing a subset of cells.
#include "engine/world/morphogens.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace benthic {
namespace {

const MorphogenParams kParams = MorphogenParams{};  // spreading 20000, 20000, 10000

// I_m(P) written out directly from SPEC §5.5.
MorphogenLevels direct_intensity(const std::vector<Vec3>& emitters,
                                 const std::vector<MorphogenLevels>& emission, const Vec3& p) {
  MorphogenLevels sum{};
  for (std::size_t i = 0; i < emitters.size(); ++i)
    for (int m = 0; m < kMorphogens; ++m)
      sum[m] += emission[i][m] / ((emitters[i] - p).squaredNorm() / kParams.spreading[m] + 1.0);
  return sum;
}

void expect_levels_near(const MorphogenLevels& actual, const MorphogenLevels& expected,
                        double relative) {
  for (int m = 0; m < kMorphogens; ++m)
    EXPECT_NEAR(actual[m], expected[m], relative * std::abs(expected[m])) << "morphogen " << m;
}

struct SmallOrganism {
  std::vector<Vec3> positions{{0, 10, 0}, {45, 20, -5}, {-30, 60, 70}, {100, -40, 10}, {5, 5, 5}};
  std::vector<MorphogenLevels> emissions{
      {0.5, 0.1, 0.0}, {0.2, 0.0, 0.9}, {0.0, 0.0, 0.0}, {0.7, 0.3, 0.3}, {0.1, 0.8, 0.2}};
};

TEST(MorphogenEmitters, ExactEmittersAreTheEmittingCellsInOrder) {
  const SmallOrganism o;
  MorphogenEmitters emitters;
  build_exact_emitters(o.positions, o.emissions, emitters);
  ASSERT_EQ(emitters.size(), 4u);  // cell 2 emits nothing
  const std::size_t cells[] = {0, 1, 3, 4};
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(emitters.x[k], o.positions[cells[k]].x());
    EXPECT_EQ(emitters.z[k], o.positions[cells[k]].z());
    for (int m = 0; m < kMorphogens; ++m)
      EXPECT_EQ(emitters.emission[m][k], o.emissions[cells[k]][m]);
  }
}

TEST(MorphogenEmitters, BinnedEmittersAreCubeCentroidsWithMeanEmission) {
  // Cubes of 80: cells 0, 1 and 4 share cube (0, 0, 0) (cell 2 is in (-1, 0, 0), cell 3 in
  // (1, -1, 0)), so the cube's source sits at their centroid with their mean emission.
  const std::vector<Vec3> positions{
      {10, 10, 10}, {70, 50, 20}, {-1, 30, 30}, {90, -40, 10}, {40, 0, 79}};
  const std::vector<MorphogenLevels> emissions{
      {0.3, 0.0, 0.6}, {0.6, 0.0, 0.0}, {0.1, 0.2, 0.3}, {0.0, 0.5, 0.0}, {0.0, 0.0, 0.3}};
  MorphogenEmitters emitters;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;
  build_binned_emitters(80.0, positions, emissions, emitters, keys);
  ASSERT_EQ(emitters.size(), 3u);
  // Ordered by cube index (x first): (-1,0,0), (0,0,0), (1,-1,0).
  EXPECT_EQ(emitters.x[0], -1.0);
  EXPECT_EQ(emitters.emission[2][0], 0.3);
  EXPECT_DOUBLE_EQ(emitters.x[1], 40.0);
  EXPECT_DOUBLE_EQ(emitters.y[1], 20.0);
  EXPECT_DOUBLE_EQ(emitters.z[1], 109.0 / 3.0);
  EXPECT_DOUBLE_EQ(emitters.emission[0][1], 0.3);
  EXPECT_DOUBLE_EQ(emitters.emission[1][1], 0.0);
  EXPECT_DOUBLE_EQ(emitters.emission[2][1], 0.3);
  EXPECT_EQ(emitters.x[2], 90.0);
  EXPECT_EQ(emitters.emission[1][2], 0.5);
}

TEST(MorphogenEmitters, BinnedMeanCountsSilentCellsAndDropsSilentCubes) {
  // A silent cell dilutes its cube's mean (it counts in the mean); a cube of silent cells emits
  // nothing and is dropped.
  const std::vector<Vec3> positions{{10, 10, 10}, {20, 10, 10}, {500, 10, 10}};
  const std::vector<MorphogenLevels> emissions{{0.8, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  MorphogenEmitters emitters;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;
  build_binned_emitters(80.0, positions, emissions, emitters, keys);
  ASSERT_EQ(emitters.size(), 1u);
  EXPECT_DOUBLE_EQ(emitters.emission[0][0], 0.4);
  EXPECT_DOUBLE_EQ(emitters.x[0], 15.0);
}

TEST(MorphogenField, ExactIntensityMatchesTheDirectSum) {
  const SmallOrganism o;
  MorphogenField field(kParams);
  field.rebuild(o.positions, o.emissions);
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{45, 20, -5}, Vec3{300, 0, -200}, Vec3{-1e4, 0, 0}})
    expect_levels_near(field.intensity(p), direct_intensity(o.positions, o.emissions, p), 1e-14);
}

TEST(MorphogenField, ALoneCellSensesItsOwnEmission) {
  const std::vector<Vec3> cell{{3, -70, 8}};
  const std::vector<MorphogenLevels> emission{{0.25, 0.5, 0.75}};
  MorphogenField field(kParams);
  field.rebuild(cell, emission);
  const MorphogenLevels own = field.intensity(cell[0]);
  for (int m = 0; m < kMorphogens; ++m) EXPECT_EQ(own[m], emission[0][m]);
  // At a distance d = sqrt(s_m) the intensity is halved.
  EXPECT_NEAR(field.intensity(cell[0] + Vec3{std::sqrt(20000.0), 0, 0})[0], 0.125, 1e-15);
  EXPECT_NEAR(field.intensity(cell[0] + Vec3{0, 0, 100})[2], 0.375, 1e-15);
}

TEST(MorphogenField, BinnedIntensityUsesTheCubeSources) {
  // Two cells in one cube act as one source at their midpoint with their mean emission.
  MorphogenParams params = kParams;
  params.sources = MorphogenSources::binned;
  const std::vector<Vec3> cells{{10, 10, 10}, {30, 10, 10}};
  const std::vector<MorphogenLevels> emissions{{1.0, 0.0, 0.5}, {0.0, 0.0, 0.5}};
  MorphogenField field(params);
  field.rebuild(cells, emissions);
  const Vec3 p{20, 10, 210};
  const double d2 = 200.0 * 200.0;
  EXPECT_NEAR(field.intensity(p)[0], 0.5 / (d2 / 20000.0 + 1.0), 1e-15);
  EXPECT_EQ(field.intensity(p)[1], 0.0);
  EXPECT_NEAR(field.intensity(p)[2], 0.5 / (d2 / 10000.0 + 1.0), 1e-15);
  // The exact sources see the two cells apart.
  MorphogenField exact(kParams);
  exact.rebuild(cells, emissions);
  EXPECT_EQ(exact.emitters().size(), 2u);
  EXPECT_NEAR(exact.intensity(p)[2], 2.0 * 0.5 / ((100.0 + d2) / 10000.0 + 1.0), 1e-15);
}

TEST(MorphogenField, GradientIsNormalisedCentralDifferences) {
  const SmallOrganism o;
  MorphogenField field(kParams);
  field.rebuild(o.positions, o.emissions);
  const Vec3 at{20, 0, 30};
  const MorphogenGradients g = field.gradients(at);
  for (int m = 0; m < kMorphogens; ++m) {
    Vec3 expected;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 ahead = at, behind = at;
      ahead[axis] += 40.0, behind[axis] -= 40.0;
      expected[axis] = field.intensity(ahead)[m] - field.intensity(behind)[m];
    }
    // The same sums in the same order: equal to the bit.
    EXPECT_EQ(g[m], Vec3(expected / expected.norm())) << "morphogen " << m;
  }
}

TEST(MorphogenField, GradientPointsUphillTowardALoneEmitter) {
  const std::vector<Vec3> cell{{100, 0, 0}};
  const std::vector<MorphogenLevels> emission{{1.0, 1.0, 1.0}};
  MorphogenField field(kParams);
  field.rebuild(cell, emission);
  for (const Vec3& g : field.gradients({0, 0, 0})) {
    EXPECT_NEAR(g.norm(), 1.0, 1e-15);
    EXPECT_EQ(g, Vec3(1, 0, 0));  // the y and z differences cancel exactly
  }
}

TEST(MorphogenField, GradientIsZeroWhereTheFieldIsFlat) {
  MorphogenField field(kParams);
  const std::vector<Vec3> none;
  const std::vector<MorphogenLevels> no_emission;
  field.rebuild(none, no_emission);
  for (const Vec3& g : field.gradients({1, 2, 3})) EXPECT_EQ(g, Vec3::Zero());
  // At the centre of two equal emitters every difference cancels exactly.
  const std::vector<Vec3> pair{{-50, 0, 0}, {50, 0, 0}};
  const std::vector<MorphogenLevels> equal{{0.5, 0.5, 0.0}, {0.5, 0.5, 0.0}};
  field.rebuild(pair, equal);
  for (const Vec3& g : field.gradients({0, 0, 0})) EXPECT_EQ(g, Vec3::Zero());
}

TEST(MorphogenField, RefreshTouchesOnlyTheDueCells) {
  const SmallOrganism o;
  MorphogenField field(kParams);
  field.rebuild(o.positions, o.emissions);
  const MorphogenLevels stale{-1, -1, -1};
  std::vector<MorphogenLevels> sensed(o.positions.size(), stale);
  std::vector<MorphogenGradients> gradients(o.positions.size());
  const std::vector<std::size_t> due{1, 3};
  field.refresh(o.positions, due, sensed);
  for (std::size_t c = 0; c < o.positions.size(); ++c) {
    const bool is_due = c == 1 || c == 3;
    EXPECT_EQ(sensed[c], is_due ? field.intensity(o.positions[c]) : stale) << c;
  }
  std::vector<MorphogenLevels> sensed_too(o.positions.size(), stale);
  field.refresh(o.positions, due, sensed_too, gradients);
  EXPECT_EQ(sensed_too[3], sensed[3]);
  EXPECT_EQ(gradients[1], field.gradients(o.positions[1]));
  EXPECT_EQ(gradients[0][0], Vec3::Zero());  // untouched
}

TEST(MorphogenField, RebuildReplacesTheEmitters) {
  const SmallOrganism o;
  MorphogenField field(kParams);
  field.rebuild(o.positions, o.emissions);
  const std::vector<Vec3> one{{0, 0, 0}};
  const std::vector<MorphogenLevels> e{{0.0, 0.0, 1.0}};
  field.rebuild(one, e);
  EXPECT_EQ(field.emitters().size(), 1u);
  EXPECT_EQ(field.intensity({0, 0, 0}), (MorphogenLevels{0.0, 0.0, 1.0}));
}

TEST(MorphogenField, RejectsAWrongNumberOfSpreadings) {
  MorphogenParams params;
  params.spreading = {1.0, 2.0};
  EXPECT_THROW(MorphogenField{params}, std::invalid_argument);
}

// A random organism grown cell by cell: each new cell touches a random earlier one. Emissions
// are uniform in [0, 1), a third of them 0.
struct RandomOrganism {
  std::vector<Vec3> positions;
  std::vector<MorphogenLevels> emissions;

  RandomOrganism(std::mt19937& rng, int cells, Vec3 squash) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    positions.push_back(Vec3::Zero());
    while (static_cast<int>(positions.size()) < cells) {
      const Vec3 parent = positions[static_cast<std::size_t>(unit(rng) * positions.size())];
      Vec3 direction{normal(rng), normal(rng), normal(rng)};
      direction = direction.cwiseProduct(squash).normalized();
      positions.push_back(parent + (40.0 + 40.0 * unit(rng)) * direction);
    }
    for (std::size_t i = 0; i < positions.size(); ++i) {
      MorphogenLevels e;
      for (double& v : e) v = unit(rng) < 1.0 / 3.0 ? 0.0 : unit(rng);
      emissions.push_back(e);
    }
  }
};

TEST(MorphogenField, ThousandCellOrganismsMatchTheDirectSum) {
  // The vectorised sum adds in four lanes: equal to the sequential sum up to rounding.
  std::mt19937 rng(11);
  for (MorphogenSources sources : {MorphogenSources::exact, MorphogenSources::binned}) {
    MorphogenParams params = kParams;
    params.sources = sources;
    const RandomOrganism o(rng, 1000, {1, 0.3, 1});
    MorphogenField field(params);
    field.rebuild(o.positions, o.emissions);
    const MorphogenEmitters& e = field.emitters();
    std::vector<Vec3> emitters;
    std::vector<MorphogenLevels> emission;
    for (std::size_t i = 0; i < e.size(); ++i) {
      emitters.emplace_back(e.x[i], e.y[i], e.z[i]);
      emission.push_back({e.emission[0][i], e.emission[1][i], e.emission[2][i]});
    }
    EXPECT_EQ(e.size() < 300, sources == MorphogenSources::binned);
    for (std::size_t c = 0; c < o.positions.size(); c += 7)
      expect_levels_near(field.intensity(o.positions[c]),
                         direct_intensity(emitters, emission, o.positions[c]), 1e-13);
  }
}

}  // namespace
}  // namespace benthic
