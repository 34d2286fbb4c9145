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

TEST(PhysicsStability, DividingPairAtOneTenthOverMembraneDistanceSeparates) {
  for (double y : {300.0, -300.0}) {
    test::Scene s;
    s.add({0, y, 0});
    s.add({44, y, 0});
    s.settle_contacts();
    s.step(150 * 5);
    expect_finite(s);
    EXPECT_GT(s.distance(0, 1), 44.0) << "y = " << y;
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
