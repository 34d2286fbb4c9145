// The source index finds, in source order, every source that may reach a box: a superset of the
// brute-force answer whatever the reaches (near, far, infinite, NaN) and the boxes (inside,
// outside or across the field, huge, not finite).
#include "engine/world/source_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/random.hpp"
#include "engine/world/nutrient_sources.hpp"

namespace benthic {
namespace {

std::vector<std::uint32_t> visited(SourceIndex& index, const Vec3& lo, const Vec3& hi) {
  std::vector<std::uint32_t> out;
  index.for_each_candidate(lo, hi, [&](std::uint32_t k) { out.push_back(k); });
  return out;
}

TEST(SourceIndex, VisitsEverySourceWithinReachInSourceOrder) {
  const WorldParams params = world_params(Preset::paper);
  const std::vector<NutrientSource> sources = generate_nutrient_sources(params);
  const double reach = params.nutrient.reach;
  SourceIndex index;
  index.build(sources, 1.5 * reach, std::vector<double>(sources.size(), 0.0));
  RandomStream rng(7, Purpose::test);
  std::vector<double> reach2(sources.size());
  for (int trial = 0; trial < 300; ++trial) {
    // Mostly near reaches, some far, a few infinite or NaN; changed between boxes as drains do.
    for (std::uint32_t k = 0; k < sources.size(); ++k) {
      const double u = rng.uniform();
      reach2[k] = u < 0.8    ? std::pow(rng.uniform(0.0, 1.5 * reach), 2)
                  : u < 0.95 ? std::pow(rng.uniform(1.5 * reach, 2000.0), 2)
                  : u < 0.98 ? std::numeric_limits<double>::infinity()
                             : std::numeric_limits<double>::quiet_NaN();
      index.set_reach(k, reach2[k]);
    }
    const double half = trial % 10 == 0 ? 1e7 : rng.uniform(0.0, 200.0);
    const Vec3 centre{rng.uniform(-1200, 1200), rng.uniform(-400, 0), rng.uniform(-1200, 1200)};
    const Vec3 lo = centre - Vec3::Constant(half), hi = centre + Vec3::Constant(half);
    const std::vector<std::uint32_t> got = visited(index, lo, hi);
    for (std::size_t i = 1; i < got.size(); ++i) ASSERT_LT(got[i - 1], got[i]);
    for (const std::uint32_t k : got) ASSERT_LT(k, sources.size());
    std::size_t within = 0;
    for (std::uint32_t k = 0; k < sources.size(); ++k) {
      const Vec3& p = sources[k].position;
      const double d2 = box_distance_sq(lo, hi, p.x(), p.y(), p.z());
      if (!(d2 > reach2[k])) {  // may reach (NaN included)
        ++within;
        EXPECT_TRUE(std::binary_search(got.begin(), got.end(), k))
            << "source " << k << " at box distance^2 " << d2 << " within reach^2 " << reach2[k];
      }
    }
    // The index must also leave most sources out of a small box far from the others.
    if (half < 200 && within < 10) {
      EXPECT_LT(got.size(), sources.size());
    }
  }
}

TEST(SourceIndex, AnyBoxThatIsNotFiniteGetsEverySource) {
  const std::vector<NutrientSource> sources =
      generate_nutrient_sources(world_params(Preset::paper));
  SourceIndex index;
  index.build(sources, 360.0, std::vector<double>(sources.size(), 100.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(visited(index, Vec3{nan, 0, 0}, Vec3{0, 0, 0}).size(), sources.size());
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(visited(index, Vec3{-inf, 0, 0}, Vec3{0, 0, 0}).size(), sources.size());
}

TEST(SourceIndex, WithoutAGridEverySourceIsVisited) {
  std::vector<NutrientSource> sources(70, NutrientSource{Vec3::Zero(), 1.0, 1.0});
  sources[3].position.x() = std::numeric_limits<double>::infinity();  // no finite extent
  SourceIndex index;
  index.build(sources, 100.0, std::vector<double>(sources.size(), 1.0));
  EXPECT_EQ(visited(index, Vec3::Constant(5000), Vec3::Constant(5001)).size(), sources.size());
}

TEST(SourceIndex, ASourceWithoutAFinitePlaceIsVisitedForEveryBox) {
  std::vector<NutrientSource> sources = generate_nutrient_sources(world_params(Preset::paper));
  sources[3].position.x() = std::numeric_limits<double>::quiet_NaN();
  SourceIndex index;
  index.build(sources, 360.0, std::vector<double>(sources.size(), 1.0));  // all near
  const std::vector<std::uint32_t> got = visited(index, Vec3{5000, 0, 5000}, Vec3{5001, 1, 5001});
  EXPECT_TRUE(std::binary_search(got.begin(), got.end(), 3u));
}

}  // namespace
}  // namespace benthic
