// Adhesion (SPEC.md §3.3): anchored zero-length spring-dampers that hold, slide and break.
#include <gtest/gtest.h>

#include "engine/mechanics/contact_forces.hpp"
#include "scene.hpp"

namespace benthic {
namespace {

test::Scene pulled_pair(double pull, bool solid) {
  auto s = test::weightless_water_scene();
  s.add({0, 500, 0});
  s.add({70, 500, 0});
  if (solid) s.cells.solid.assign(2, 1);
  s.settle_contacts();
  s.cells.applied_force[0] = Vec3(-pull, 0, 0);
  s.cells.applied_force[1] = Vec3(pull, 0, 0);
  return s;
}

TEST(Adhesion, AdheredPairHoldsAgainstAWeakPull) {
  auto s = pulled_pair(0.5, false);
  for (int t = 0; t < 30; ++t) {
    s.step(150);
    ASSERT_EQ(s.contacts.size(), 1u) << "bond broke at t = " << t;
    ASSERT_LT(s.distance(0, 1), 80.0);
  }
  EXPECT_GT(s.contacts[0].alpha, 0.1);
  EXPECT_LT(s.cells.velocity[1].norm(), 0.05);  // it settled: the bond balances the pull
}

TEST(Adhesion, AdheredPairSlidesThenSeparatesUnderAStrongPull) {
  auto s = pulled_pair(20.0, false);
  bool slid = false;
  for (int i = 0; i < 150 * 30 && !s.contacts.empty(); ++i) {
    s.step();
    if (!s.contacts.empty() && s.contacts[0].elongation >= s.params.adhesion.max_bond_length)
      slid = true;
  }
  EXPECT_TRUE(slid);
  EXPECT_TRUE(s.contacts.empty());
  s.step(150);
  EXPECT_GT(s.distance(0, 1), 82.0);
}

TEST(Adhesion, BondLengthNeverExceedsItsMaximum) {
  auto s = pulled_pair(5.0, false);
  for (int i = 0; i < 3000 && !s.contacts.empty(); ++i) {
    s.step();
    if (!s.contacts.empty()) {
      ASSERT_LE(s.contacts[0].elongation, 5.0 + 1e-9);
    }
  }
}

TEST(Adhesion, NonAdhesiveContactOnlyRepels) {
  // Solid cells form no bond (alpha = 0): the same weak pull that an adhesion holds separates them,
  // and the contact force on each cell always points away from the other.
  auto s = pulled_pair(0.5, true);
  s.cells.applied_force.assign(2, Vec3::Zero());
  s.params.environment.viscosity = 0;  // the force is then the contact force alone
  for (int i = 0; i < 200; ++i) {
    s.step();
    if (s.contacts.empty()) break;
    EXPECT_EQ(s.contacts[0].alpha, 0.0);
    const Vec3 ab = s.cells.position[1] - s.cells.position[0];
    ASSERT_LE(s.cells.force[0].dot(ab), 0.0);
    ASSERT_GE(s.cells.force[1].dot(ab), 0.0);
  }
  auto weak = pulled_pair(0.5, true);
  weak.step(150 * 10);
  EXPECT_TRUE(weak.contacts.empty());
}

TEST(Adhesion, CoefficientFollowsTheSolidifyRule) {
  EXPECT_EQ(adhesion_coefficient(false, false, false), 1.0);
  EXPECT_EQ(adhesion_coefficient(true, false, false), 0.0);  // no new bond with a solid cell
  EXPECT_EQ(adhesion_coefficient(true, true, true), 1.0);    // an existing bond lasts
}

TEST(Adhesion, AnchorsOnlyMoveInwardAndStayDeeperThanTheMinimum) {
  auto s = test::weightless_water_scene();
  s.add({0, 500, 0});
  s.add({75, 500, 0});
  s.cells.applied_force[0] = Vec3(2, 0, 0);
  s.cells.applied_force[1] = Vec3(-2, 0, 0);
  s.settle_contacts();
  double depth = s.contacts[0].anchor_depth_a;
  for (int i = 0; i < 2000; ++i) {
    s.step();
    ASSERT_EQ(s.contacts.size(), 1u);
    ASSERT_LE(s.contacts[0].anchor_depth_a, depth + s.params.adhesion.bond_reach);
    ASSERT_GE(s.contacts[0].anchor_depth_a, 8.0);
    depth = std::min(depth, s.contacts[0].anchor_depth_a);
  }
  EXPECT_LT(depth, 37.5);  // pressed together: the anchor moved in from the first plane
}

}  // namespace
}  // namespace benthic
