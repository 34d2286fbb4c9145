// Stability of the physics (issue: no NaN from heavily overlapping starts; a non-finite state
// is reported, never carried on).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/mechanics/numerical_error.hpp"
#include "scene.hpp"

namespace benthic {
namespace {

void expect_finite(const test::Scene& s) {
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    ASSERT_TRUE(s.cells.position[i].allFinite());
    ASSERT_TRUE(std::isfinite(s.cells.radius[i]));
    ASSERT_TRUE(std::isfinite(s.cells.pressure[i]));
  }
}

TEST(PhysicsStability, TwoCellsAtTheSameCentreStayFinite) {
  for (double y : {300.0, -300.0}) {
    test::Scene s;
    s.add({0, y, 0});
    s.add({0, y, 0});
    s.settle_contacts();
    for (int i = 0; i < 3000; ++i) {
      s.step();
      expect_finite(s);
    }
  }
}

TEST(PhysicsStability, DividingPairAtOneTenthOverMembraneDistanceSeparatesUnlessBonded) {
  for (double y : {300.0, -300.0}) {
    for (bool bonded : {false, true}) {
      test::Scene s;
      s.add({0, y, 0});
      s.add({44, y, 0});
      // Solid cells form no bond: pressure alone acts and pushes them apart.
      if (!bonded) s.cells.solid[0] = s.cells.solid[1] = 1;
      s.settle_contacts();
      s.step(150 * 5);
      expect_finite(s);
      if (bonded) {
        // A resting bond stays stretched by twice the reach (SPEC 3.3): the pair keeps together.
        ASSERT_EQ(s.contacts.size(), 1u) << "y = " << y;
        EXPECT_LT(s.distance(0, 1), 44.0) << "y = " << y;
      } else {
        EXPECT_GT(s.distance(0, 1), 44.0) << "y = " << y;
      }
    }
  }
}

TEST(PhysicsStability, DenseClumpInBothMediaStaysFinite) {
  test::Scene s;
  for (int i = 0; i < 60; ++i) s.add({(i % 4) * 20.0, (i / 4) * 12.0 - 90.0, (i % 3) * 15.0}, 1.5);
  s.settle_contacts();
  for (int i = 0; i < 1500; ++i) {
    s.step();
    expect_finite(s);
  }
}

TEST(PhysicsStability, NonFiniteStateIsReported) {
  test::Scene s;
  s.add({0, 300, 0});
  s.cells.velocity[0] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(s.step(), NumericalError);
}

}  // namespace
}  // namespace benthic
