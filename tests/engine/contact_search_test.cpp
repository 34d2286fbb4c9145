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

// The three ways a kept candidate list could miss a pair, each built on purpose: two cells of
// interest (0 and 1) and six far away, so that one stale cell refreshes the list instead of
// rebuilding it. Radii are set by hand, skin = 12; the search runs with no contacts kept, so
// the pair must be found once it touches.
struct KeptListScene {
  test::Scene s;
  KeptListScene(double radius_0, double radius_1, const Vec3& at_1) {
    s.add({0, 0, 0});
    s.add(at_1);
    for (int k = 0; k < 6; ++k) s.add({0, 5000.0 + 500.0 * k, 0});
    s.cells.radius[0] = radius_0;
    s.cells.radius[1] = radius_1;
    search();
  }
  void search() {
    s.contacts.clear();
    s.settle_contacts();
  }
  bool touching_pair_found() {
    search();
    EXPECT_EQ(brute_force_pairs(s.cells, s.params.mechanics.contact_tolerance).count({0, 1}), 1u)
        << "the scene is meant to make the pair touch";
    return s.contacts.size() == 1 && s.contacts[0].a == 0 && s.contacts[0].b == 1;
  }
};

TEST(ContactSearch, KeptListFindsAPairWhoseCellMovedAwayAndBackWithinHalfTheSkin) {
  // 93 apart (R 40 + 40 + skin 12 = 92: not candidates). Cell 1 moves 5.5 away (up to date);
  // cell 0 moves 7 (stale) to 95.7 from 1: its new candidates need 1's movement in the margin.
  KeptListScene k(40, 40, {93, 0, 0});
  k.s.cells.position[1] = {98.5, 0, 0};
  k.s.cells.position[0] = {3, 6.4, 0};
  k.search();
  // Cell 1 comes back to 5.9 before its reference, cell 0 moves 5.9 toward it: 78.4 < 80 apart.
  k.s.cells.position[1] = {87.1, 0, 0};
  const Vec3 toward = (k.s.cells.position[1] - k.s.cells.position[0]).normalized();
  k.s.cells.position[0] += 5.9 * toward;
  EXPECT_TRUE(k.touching_pair_found());
}

TEST(ContactSearch, KeptListFindsAPairWhoseCellShrankAndGrewBack) {
  // 103 apart with R 40 and 50 (102: not candidates). Cell 1 shrinks to 30 (up to date); cell 0
  // moves 7 toward it (stale), 96 apart: its new candidates need 1's shrinkage in the margin.
  KeptListScene k(40, 50, {103, 0, 0});
  k.s.cells.radius[1] = 30;
  k.s.cells.position[0] = {7, 0, 0};
  k.search();
  // Cell 1 grows back to 5.9 beyond its reference radius, cell 0 moves 5.9 on: 90.1 < 95.9.
  k.s.cells.radius[1] = 55.9;
  k.s.cells.position[0] = {12.9, 0, 0};
  EXPECT_TRUE(k.touching_pair_found());
}

TEST(ContactSearch, KeptListFindsAPairWhoseCellGrewWithoutMoving) {
  // 95 apart with R 40 + 40 (not candidates); cell 1 grows to 56 in place: 95 < 96.
  KeptListScene k(40, 40, {95, 0, 0});
  k.s.cells.radius[1] = 56;
  EXPECT_TRUE(k.touching_pair_found());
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

namespace benthic {
namespace {

// After every step of a scene where cells grow, divide and die, every pair that satisfies the
// contact criterion is in contact: the Verlet list never misses a pair.
TEST(ContactSearch, CandidateListMissesNoPairWhileCellsGrowDivideAndDie) {
  test::Scene s;
  s.add({0, -20, 0});
  RandomStream rng(3, Purpose::test);
  std::uint32_t next_id = 1;
  for (int step = 0; step < 2600; ++step) {
    const std::size_t n = s.cells.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (s.cells.relative_volume[i] >= 2.0 && s.cells.size() < 120) {
        Vec3 axis(rng.normal(), rng.normal(), rng.normal());
        axis.normalize();
        s.cells.set_relative_volume(i, 1.0, s.params);
        s.cells.radius[i] = 40;
        s.cells.position[i] -= 4.4 * axis;
        s.cells.add(CellId{next_id++}, s.cells.position[i] + 44.0 * axis, 1.0, s.params);
      } else {
        s.cells.set_relative_volume(i, std::min(2.0, s.cells.relative_volume[i] + 0.004), s.params);
      }
    }
    if (step % 500 == 499 && s.cells.size() > 4) {  // a few deaths
      std::vector<std::uint8_t> keep(s.cells.size(), 1);
      keep[1] = keep[s.cells.size() / 2] = 0;
      remap_contacts(s.contacts, keep);
      s.cells.compact(keep);
    }
    s.step();
    ContactAdjacency adjacency;
    adjacency.rebuild(s.contacts, s.cells.size());
    std::set<std::pair<std::uint32_t, std::uint32_t>> in_contact;
    for (const Contact& c : s.contacts) in_contact.emplace(c.a, c.b);
    for (std::uint32_t i = 0; i < s.cells.size(); ++i)
      for (std::uint32_t j = i + 1; j < s.cells.size(); ++j) {
        const Vec3 delta = s.cells.position[j] - s.cells.position[i];
        const double d = delta.norm();
        if (d >= s.cells.radius[i] + s.cells.radius[j] || d < 1e-9) continue;
        const Vec3 u = delta / d;
        const double membranes = membrane_distance(i, u, s.cells, s.contacts, adjacency) +
                                 membrane_distance(j, -u, s.cells, s.contacts, adjacency);
        if (d < s.params.mechanics.contact_tolerance * membranes) {
          ASSERT_TRUE(in_contact.count({i, j})) << "step " << step << " pair " << i << "," << j;
        }
      }
  }
  EXPECT_GT(s.cells.size(), 40u);
}

}  // namespace
}  // namespace benthic
