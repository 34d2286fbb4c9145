// Collisions (SPEC.md §3.2): pressure-driven repulsion between overlapping cells.
#include <gtest/gtest.h>

#include <cmath>

#include "scene.hpp"

namespace benthic {
namespace {

TEST(Collision, OverlappingEqualCellsInWaterSeparateTowardTheirRestDiameter) {
  // Without adhesion the pressure is positive exactly while the cells overlap, so the pair moves
  // apart toward the separation where their rest spheres just touch, d = 2 R_r, and never beyond.
  // Near contact the force falls as the cube of the overlap while drag stays linear, so the
  // approach is slow (algebraic): the test checks it is monotone and bounded.
  auto s = test::weightless_water_scene();
  s.add({0, 500, 0});
  s.add({60, 500, 0});
  s.cells.solid.assign(2, 1);  // solid cells never adhere: alpha = 0
  s.settle_contacts();
  ASSERT_EQ(s.contacts.size(), 1u);
  double previous = s.distance(0, 1);
  for (int t = 0; t < 160; ++t) {
    s.step(150);
    const double d = s.distance(0, 1);
    ASSERT_GE(d, previous - 1e-12) << "at t = " << t;
    ASSERT_LE(d, 80.0) << "at t = " << t;
    previous = d;
    if (t == 39) {
      EXPECT_GT(d, 77.0);
    }
  }
  EXPECT_GT(previous, 78.5);
  EXPECT_LT(s.cells.velocity[0].norm(), 0.01);
  EXPECT_NEAR(s.cells.radius[0], 40.0, 0.05);
  EXPECT_NEAR(s.momentum().norm(), 0.0, 1e-12);  // symmetric: drag and contacts balance
}

TEST(Collision, CellsThatTouchWithoutPushStayAtRest) {
  for (double y : {500.0, -300.0}) {
    auto s = test::weightless_water_scene();
    s.add({0, y, 0});
    s.add({80, y, 0});
    s.settle_contacts();
    s.step(3000);
    EXPECT_DOUBLE_EQ(s.cells.position[0].x(), 0.0) << "y = " << y;
    EXPECT_DOUBLE_EQ(s.cells.position[1].x(), 80.0) << "y = " << y;
    EXPECT_DOUBLE_EQ(s.cells.position[0].y(), y);
  }
}

TEST(Collision, ContactForcesConserveMomentumInWater) {
  auto s = test::weightless_water_scene();
  s.params.environment.viscosity = 0;  // no drag: only contact forces act
  s.add({0, 500, 0});
  s.add({55, 510, 5}, 1.5);
  s.add({20, 560, -30});
  s.cells.velocity[0] = Vec3(3, 0, 1);
  s.cells.solid.assign(3, 1);
  s.settle_contacts();
  const Vec3 before = s.momentum();
  s.step(600);
  const Vec3 after = s.momentum();
  EXPECT_NEAR((after - before).norm(), 0.0, 1e-12 * (1 + before.norm()));
  EXPECT_GT(s.distance(0, 1), 60.0);  // they did push each other
}

TEST(Collision, PairOfPressedCellsInTheGroundSettlesWhereTheForceMeetsTheThreshold) {
  // In the mud a cell moves only while the force on it exceeds F_th = 0.0002 pi R_d^2, so two
  // pressed cells stop where the collision force A_c (P_a + P_b) falls to F_th. The quasi-static
  // prediction solves, for each separation d, the stationary dynamic radius (F_v = F_a) and
  // then the force balance, independently of the engine.
  auto s = test::weightless_water_scene();
  s.add({0, -500, 0});
  s.add({62, -500, 0});
  s.cells.solid.assign(2, 1);
  s.settle_contacts();
  s.step(150 * 200);
  const double d_sim = s.distance(0, 1);

  const auto& m = s.params.mechanics;
  const double rr = 40.0, vr = 4.0 / 3.0 * M_PI * rr * rr * rr, ar = 4.0 * M_PI * rr * rr;
  auto state = [&](double d, double r, double& fv, double& fa, double& area) {
    const double h = std::clamp(r - d / 2, 0.0, 2 * r);
    const double v = 4.0 / 3.0 * M_PI * r * r * r - M_PI * h * h * (3 * r - h) / 3;
    area = 4 * M_PI * r * r - M_PI * h * h;
    fv = m.incompressibility * (vr - v);
    fa = m.membrane_stiffness * (area - ar);
  };
  auto stationary_radius = [&](double d) {
    double lo = rr, hi = 2 * rr, fv, fa, area;
    state(d, lo, fv, fa, area);
    if (fv - fa <= 0) return lo;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      state(d, mid, fv, fa, area);
      (fv - fa > 0 ? lo : hi) = mid;
    }
    return lo;
  };
  auto excess_force = [&](double d) {
    const double r = stationary_radius(d);
    double fv, fa, area;
    state(d, r, fv, fa, area);
    const double disk = M_PI * (r * r - d * d / 4);
    return disk * 2 * std::max(0.0, fv / area) -
           s.params.environment.ground_threshold * M_PI * r * r;
  };
  double lo = 50, hi = 80;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess_force(mid) > 0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(d_sim, lo, 0.05) << "predicted " << lo;
  EXPECT_LT(d_sim, 79.0);  // they stay pressed: the mud holds them
}

}  // namespace
}  // namespace benthic
