// Neighbour search (SPEC.md §3.4): the grid finds exactly the pairs an all-pairs check finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "engine/core/random.hpp"
#include "scene.hpp"

namespace benthic {
namespace {

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const CellStore& cells,
                                                                    double tolerance) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t i = 0; i < cells.size(); ++i)
    for (std::uint32_t j = i + 1; j < cells.size(); ++j) {
      const double d = (cells.position[i] - cells.position[j]).norm();
      const double reach = cells.radius[i] + cells.radius[j];
      // With no existing contact, a membrane distance is the dynamic radius.
      if (d < reach && d < tolerance * reach) pairs.emplace(i, j);
    }
  return pairs;
}

TEST(ContactSearch, GridFindsExactlyTheBruteForcePairsOnRandomClouds) {
  for (int n : {1, 2, 10, 100, 1000, 5000}) {
    test::Scene s;
    RandomStream rng(n, Purpose::test);
    // A cloud dense enough that cells touch, with mixed radii and a few far outliers.
    const double side = 60.0 * std::cbrt(static_cast<double>(n)) + 1;
    for (int i = 0; i < n; ++i) {
      Vec3 p(rng.uniform(-side, side), rng.uniform(-side, side), rng.uniform(-side, side));
      if (i % 97 == 5) p *= 40;
      const std::size_t k = s.add(p, rng.uniform(1.0, 2.0));
      s.cells.radius[k] = s.cells.rest_radius[k] * rng.uniform(1.0, 1.3);
    }
    s.settle_contacts();
    std::set<std::pair<std::uint32_t, std::uint32_t>> found;
    for (const Contact& c : s.contacts) {
      ASSERT_LT(c.a, c.b);
      ASSERT_TRUE(found.emplace(c.a, c.b).second) << "duplicate contact";
    }
    EXPECT_EQ(found, brute_force_pairs(s.cells, s.params.mechanics.contact_tolerance))
        << "n = " << n;
    EXPECT_TRUE(std::is_sorted(s.contacts.begin(), s.contacts.end(),
                               [](const Contact& x, const Contact& y) {
                                 return std::pair(x.a, x.b) < std::pair(y.a, y.b);
                               }));
    // A second search adds nothing: existing contacts are recognised.
    const std::size_t before = s.contacts.size();
    s.settle_contacts();
    EXPECT_EQ(s.contacts.size(), before);
  }
}

TEST(ContactSearch, ExistingContactPlanesShortenTheMembraneDistance) {
  // Three cells in a row, the middle one already touching both: the outer two are within
  // R_a + R_b of each other only through the middle cell, and do not get a contact.
  test::Scene s;
  s.add({0, -500, 0});
  s.add({40, -500, 0});
  s.settle_contacts();  // 0 and 1 touch: 0's membrane toward +x is now its plane, 20 away
  s.add({78, -500, 0});
  s.settle_contacts();
  std::set<std::pair<std::uint32_t, std::uint32_t>> found;
  for (const Contact& c : s.contacts) found.emplace(c.a, c.b);
  EXPECT_TRUE(found.count({0, 1}));
  EXPECT_TRUE(found.count({1, 2}));
  EXPECT_FALSE(found.count({0, 2}));
}

}  // namespace
}  // namespace benthic
