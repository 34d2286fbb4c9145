// Nutrient sources (SPEC §2.2) and the nutrient gradient (SPEC §5.5): the world generator's test
// vectors, the sensed values of the seed, the dead band, depletion, and the agreement between the
// per-source and the summed paths.
#include "engine/world/nutrient_sources.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace benthic {
namespace {

NutrientParams single_source_params(int reach_exponent) {
  NutrientParams p;
  p.reach_exponent = reach_exponent;
  return p;
}

TEST(NutrientSources, Original2016GeneratorMatchesSpecTestVectors) {
  const WorldParams params = world_params(Preset::original_2016);
  const std::vector<NutrientSource> sources = generate_nutrient_sources(params);
  ASSERT_EQ(sources.size(), 180u);
  const struct {
    Vec3 position;
    double content;
  } expected[] = {{{-832.5609, -489.6170, -500.6131}, 9.423151},
                  {{-826.8861, -250.0112, -236.6368}, 2.276370},
                  {{597.9702, -923.9955, -264.7926}, 28.913383}};
  for (int i = 0; i < 3; ++i) {
    const NutrientSource& s = sources[static_cast<std::size_t>(i + 1)];
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_NEAR(s.position[axis], expected[i].position[axis], 1e-4) << "source " << i + 1;
    EXPECT_NEAR(s.content, expected[i].content, 1e-6) << "source " << i + 1;
    EXPECT_EQ(s.initial, s.content);
  }
}

TEST(NutrientSources, SourceZeroSitsAtTheSeedWithContentQ) {
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    const WorldParams params = world_params(preset);
    const std::vector<NutrientSource> sources = generate_nutrient_sources(params);
    ASSERT_EQ(sources.size(), static_cast<std::size_t>(params.nutrient.sources));
    EXPECT_EQ(sources[0].position, params.simulation.seed_position);
    EXPECT_EQ(sources[0].content, params.nutrient.quantity);
    EXPECT_EQ(sources[0].initial, params.nutrient.quantity);
  }
}

TEST(NutrientSources, SourcesFillTheGroundBoxAndDeepOnesHoldMore) {
  const WorldParams params = world_params(Preset::paper);
  const std::vector<NutrientSource> sources = generate_nutrient_sources(params);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (std::size_t i = 1; i < sources.size(); ++i) {
    const Vec3& p = sources[i].position;
    EXPECT_GE(p.x(), -850.0);
    EXPECT_LT(p.x(), 850.0);
    EXPECT_GE(p.z(), -850.0);
    EXPECT_LT(p.z(), 850.0);
    EXPECT_GE(p.y(), -1100.0);
    EXPECT_LT(p.y(), -100.0);
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
    min_y = std::min(min_y, p.y()), max_y = std::max(max_y, p.y());
    const double depth = std::abs(p.y());
    EXPECT_DOUBLE_EQ(sources[i].content, 0.03 * (1.0 + 0.035 * std::pow(depth, 1.5)));
  }
  // 199 uniform draws spread over most of the box.
  EXPECT_LT(min_x, -700.0);
  EXPECT_GT(max_x, 700.0);
  EXPECT_LT(min_y, -1000.0);
  EXPECT_GT(max_y, -200.0);
}

TEST(NutrientSources, TheLayoutIsAPureFunctionOfTheSeed) {
  WorldParams params = world_params(Preset::paper);
  const auto a = generate_nutrient_sources(params);
  const auto b = generate_nutrient_sources(params);
  params.simulation.seed = 1001;
  const auto c = generate_nutrient_sources(params);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].position, b[i].position);
  EXPECT_NE(a[1].position, c[1].position);
}

TEST(NutrientSources, BothPresetsDrawTheSamePositions) {
  // The generator and the box are shared: only the count and the contents differ.
  const auto paper = generate_nutrient_sources(world_params(Preset::paper));
  const auto original = generate_nutrient_sources(world_params(Preset::original_2016));
  for (std::size_t i = 1; i < original.size(); ++i)
    EXPECT_EQ(paper[i].position, original[i].position);
}

TEST(NutrientField, SeedAtItsStartSensesTheSpecValue) {
  const struct {
    Preset preset;
    double expected;
  } cases[] = {{Preset::original_2016, 0.6251}, {Preset::paper, 1.8751}};
  for (const auto& c : cases) {
    const WorldParams params = world_params(c.preset);
    NutrientField field(params.nutrient);
    field.update(generate_nutrient_sources(params));
    EXPECT_NEAR(field.sensed(params.simulation.seed_position), c.expected, 5e-5)
        << enum_name(c.preset);
  }
}

TEST(NutrientField, SummedPathEqualsPerSourceSumToTheBit) {
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    const WorldParams params = world_params(preset);
    std::vector<NutrientSource> sources = generate_nutrient_sources(params);
    sources[3].content *= 0.3;  // a partly drained source
    sources[5].content = 0.0;   // an exhausted one
    NutrientField field(params.nutrient);
    field.update(sources);
    for (const Vec3& p :
         {Vec3{0, -60, 0}, Vec3{-800, -480, -490}, Vec3{590, -900, -250}, Vec3{100, -300, 20}}) {
      for (double kappa : {1.0, 3.0}) {
        double direct = 0.0;
        for (const NutrientSource& s : sources)
          direct += available_nutrient(params.nutrient, s, p, kappa);
        EXPECT_EQ(field.available(p, kappa), direct);
      }
    }
  }
}

TEST(NutrientField, SensingAllCellsEqualsSensingEachToTheBit) {
  // `sense` skips, per group of cells, the sources that cannot reach them; depleted sources
  // reach farther and must still be seen.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    const WorldParams params = world_params(preset);
    std::vector<NutrientSource> sources = generate_nutrient_sources(params);
    for (std::size_t i = 0; i < sources.size(); i += 3) sources[i].content *= 0.05 + unit(rng);
    sources[7].content = 0.0;
    NutrientField field(params.nutrient);
    field.update(sources);
    std::vector<Vec3> cells;
    for (int i = 0; i < 500; ++i)  // a wandering organism: groups of 32 cover varied regions
      cells.push_back(Vec3{1800 * unit(rng) - 900, -1200 * unit(rng) + 40, 1800 * unit(rng) - 900});
    for (int i = 0; i < 200; ++i)  // and a compact one
      cells.push_back(Vec3{200 * unit(rng) - 100, -300 * unit(rng) - 20, 200 * unit(rng) - 100});
    std::vector<double> sensed(cells.size(), -1.0);
    field.sense(cells, sensed);
    int positive = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      ASSERT_EQ(sensed[i], field.sensed(cells[i])) << "cell " << i;
      positive += sensed[i] > 0.0;
    }
    EXPECT_GT(positive, 300);
  }
}

TEST(NutrientField, KeptCandidatesOfAFewCellsFollowMovesAndDrainsToTheBit) {
  // A few cells (one sensing group, whose candidates are kept from call to call) wander in steps
  // that sometimes leave the kept box, while sources are drained, some far ones almost to
  // nothing (their reach grows into the box); the field hears only of the drained sources.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    const WorldParams params = world_params(preset);
    std::vector<NutrientSource> sources = generate_nutrient_sources(params);
    NutrientField field(params.nutrient);
    field.update(sources);
    std::vector<Vec3> cells;
    for (int i = 0; i < 5; ++i)
      cells.push_back(params.simulation.seed_position + Vec3{10.0 * i, 0, 0});
    std::vector<double> sensed(cells.size());
    int positive = 0;
    for (int step = 0; step < 400; ++step) {
      const double stride = step % 50 == 0 ? 60.0 : 2.0;
      for (Vec3& c : cells)
        c += stride * Vec3{unit(rng) - 0.5, 0.6 * (unit(rng) - 0.6), unit(rng) - 0.5};
      std::vector<std::uint32_t> changed;
      for (int k = 0; k < 3; ++k) {
        const auto i = static_cast<std::uint32_t>(unit(rng) * static_cast<double>(sources.size()));
        sources[i].content *= step % 7 == 0 ? 1e-3 : 0.9;
        changed.push_back(i);
      }
      field.update(sources, changed);
      field.sense(cells, sensed);
      NutrientField fresh(params.nutrient);
      fresh.update(sources);
      for (std::size_t i = 0; i < cells.size(); ++i) {
        ASSERT_EQ(sensed[i], fresh.sensed(cells[i])) << "step " << step << ", cell " << i;
        positive += sensed[i] > 0.0;
      }
    }
    EXPECT_GT(positive, 100);
  }
}

TEST(AvailableNutrient, NothingAboveSenseBelow) {
  const NutrientParams p = single_source_params(1);
  const NutrientSource s{{0, -60, 0}, 1.0, 1.0};
  EXPECT_GT(available_nutrient(p, s, {0, -50, 0}, 1.0), 0.0);  // y = -50 is not above -50
  EXPECT_EQ(available_nutrient(p, s, {0, std::nextafter(-50.0, 0.0), 0}, 1.0), 0.0);
  EXPECT_EQ(available_nutrient(p, s, {0, 10, 0}, 1.0), 0.0);
  NutrientField field(p);
  const NutrientSource sources[] = {s};
  field.update(sources);
  EXPECT_EQ(field.sensed({0, -49.99, 0}), 0.0);
  EXPECT_GT(field.sensed({0, -50.0, 0}), 0.0);
}

TEST(AvailableNutrient, FollowsTheFormulaForBothReachExponents) {
  for (int e : {1, 2}) {
    const NutrientParams p = single_source_params(e);
    const NutrientSource s{{10, -500, 20}, 0.6, 2.0};  // r = 0.3
    const double r = 0.3, d = 100.0;
    for (double kappa : {1.0, 3.0}) {
      const double expected = 0.6 * (1.0 - std::pow(d / 240.0, e) * r * kappa) * r;
      EXPECT_NEAR(available_nutrient(p, s, {10, -500, 20 + d}, kappa), expected, 1e-15);
    }
  }
}

TEST(AvailableNutrient, DepletionLowersThePeakAsRatioSquaredAndMovesTheZero) {
  // A_s(0) = C_t r = C_t0 r^2; the zero of A_s is at d = R_t0 / (r kappa)^(1/e).
  for (int e : {1, 2}) {
    const NutrientParams p = single_source_params(e);
    const Vec3 centre{0, -500, 0};
    const NutrientSource full{centre, 2.0, 2.0};
    const NutrientSource half{centre, 1.0, 2.0};
    EXPECT_DOUBLE_EQ(available_nutrient(p, half, centre, 1.0),
                     0.25 * available_nutrient(p, full, centre, 1.0));
    for (const NutrientSource& s : {full, half}) {
      const double r = s.content / s.initial;
      for (double kappa : {1.0, 3.0}) {
        const double zero = 240.0 / std::pow(r * kappa, 1.0 / e);
        EXPECT_GT(available_nutrient(p, s, centre + Vec3{0, 0, 0.999 * zero}, kappa), 0.0);
        EXPECT_EQ(available_nutrient(p, s, centre + Vec3{0, 0, 1.001 * zero}, kappa), 0.0);
      }
    }
    // Within half the reach a depleted source offers less; beyond the full source's zero it
    // still offers some (its reach term shrinks with r). kappa = 3 offers less everywhere.
    for (double d = 0.0; d < 120.0; d += 10.0) {
      const Vec3 at = centre + Vec3{d, 0, 0};
      EXPECT_LT(available_nutrient(p, half, at, 1.0), available_nutrient(p, full, at, 1.0)) << d;
    }
    const Vec3 beyond = centre + Vec3{250, 0, 0};
    EXPECT_EQ(available_nutrient(p, full, beyond, 1.0), 0.0);
    EXPECT_GT(available_nutrient(p, half, beyond, 1.0), 0.0);
    for (double d = 0.0; d < 500.0; d += 10.0) {
      const Vec3 at = centre + Vec3{d, 0, 0};
      for (const NutrientSource& s : {full, half}) {
        EXPECT_LE(available_nutrient(p, s, at, 3.0), available_nutrient(p, s, at, 1.0)) << d;
        EXPECT_GE(available_nutrient(p, s, at, 3.0), 0.0);
      }
    }
  }
}

TEST(AvailableNutrient, AnExhaustedSourceOffersNothing) {
  const NutrientParams p = single_source_params(2);
  const Vec3 centre{0, -500, 0};
  for (double content : {0.0, -0.1}) {
    const NutrientSource s{centre, content, 1.0};
    EXPECT_EQ(available_nutrient(p, s, centre, 1.0), 0.0);
    NutrientField field(p);
    const NutrientSource sources[] = {s};
    field.update(sources);
    EXPECT_EQ(field.sensed(centre), 0.0);
    EXPECT_EQ(field.gradient(centre + Vec3{50, 0, 0}), Vec3::Zero());
  }
}

TEST(NutrientGradient, PointsTowardALoneSourceWithUnitLength) {
  // With e = 2 the field is quadratic inside the reach, so central differences are exact and
  // the gradient is exactly radial; with e = 1 (a cone) they are radial to a few 1e-3.
  for (int e : {1, 2}) {
    const NutrientParams p = single_source_params(e);
    const Vec3 source{30, -600, -40};
    NutrientField field(p);
    const NutrientSource sources[] = {{source, 1.0, 1.0}};
    field.update(sources);
    const Vec3 at{-20, -560, 0};
    const Vec3 g = field.gradient(at);
    EXPECT_NEAR(g.norm(), 1.0, 1e-15);
    EXPECT_GT(g.dot((source - at).normalized()), e == 2 ? 1.0 - 1e-12 : 0.995);
  }
}

TEST(NutrientGradient, IsCentralDifferencesOfTheKappaThreeField) {
  const WorldParams params = world_params(Preset::original_2016);
  const std::vector<NutrientSource> sources = generate_nutrient_sources(params);
  NutrientField field(params.nutrient);
  field.update(sources);
  const Vec3 at{-800, -470, -480};
  Vec3 expected;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 ahead = at, behind = at;
    ahead[axis] += 40.0, behind[axis] -= 40.0;
    expected[axis] = field.available(ahead, 3.0) - field.available(behind, 3.0);
  }
  ASSERT_GT(expected.norm(), 0.0);
  EXPECT_EQ(field.gradient(at), Vec3(expected / expected.norm()));
  EXPECT_EQ(nutrient_gradient(params.nutrient, sources, at), field.gradient(at));
}

TEST(NutrientGradient, TheFreeFunctionSeesDrainedSourcesAtOnce) {
  const NutrientParams p = single_source_params(2);
  std::vector<NutrientSource> sources{{{0, -600, 0}, 1.0, 1.0}, {{300, -600, 0}, 1.0, 1.0}};
  const Vec3 at{150, -600, 20};
  NutrientField field(p);
  field.update(sources);
  EXPECT_NEAR(field.gradient(at).x(), 0.0, 1e-12);  // halfway between equal sources
  sources[1].content = 0.2;                         // absorption drains the right one
  EXPECT_LT(nutrient_gradient(p, sources, at).x(), -0.5);
  EXPECT_NEAR(field.gradient(at).x(), 0.0, 1e-12);  // the snapshot has not seen it
  field.update(sources);
  EXPECT_EQ(field.gradient(at), nutrient_gradient(p, sources, at));
}

TEST(NutrientGradient, NearTheSurfaceItPointsDownBecauseUpperSamplesReadZero) {
  // The seed at y = -80: its upper sample at y = -40 is in the dead band and reads 0, so the
  // gradient points into the ground (and dn_axis_sign = -1 turns the axis toward the water).
  const WorldParams params = world_params(Preset::paper);
  NutrientField field(params.nutrient);
  field.update(generate_nutrient_sources(params));
  const Vec3 g = field.gradient(params.simulation.seed_position);
  EXPECT_LT(g.y(), -0.9);
}

TEST(NutrientGradient, ZeroWhereNoSourceReaches) {
  const NutrientParams p = single_source_params(2);
  NutrientField field(p);
  const NutrientSource sources[] = {{{0, -600, 0}, 1.0, 1.0}};
  field.update(sources);
  EXPECT_EQ(field.gradient({0, -600, 1000}), Vec3::Zero());
  EXPECT_EQ(field.gradient({0, 100, 0}), Vec3::Zero());
}

TEST(NutrientField, RejectsAnUnsupportedReachExponent) {
  NutrientParams p;
  p.reach_exponent = 3;
  EXPECT_THROW(NutrientField{p}, std::invalid_argument);
}

}  // namespace
}  // namespace benthic
