// Volume conservation through the dynamic radius (SPEC.md §3.1).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/mechanics/contact_geometry.hpp"
#include "engine/mechanics/volume.hpp"
#include "scene.hpp"

namespace benthic {
namespace {

TEST(Volume, CapFormulasMatchTheSphereCap) {
  const double r = 40, h = 7;
  const double rho2 = h * (2 * r - h);
  EXPECT_NEAR(cap_volume(r, h), M_PI * h / 6 * (3 * rho2 + h * h), 1e-9);
  EXPECT_NEAR(cap_area_loss(h), 2 * M_PI * r * h - M_PI * rho2, 1e-9);
  EXPECT_NEAR(cap_volume(r, 2 * r), sphere_volume(r), 1e-6);
}

TEST(Volume, RadicalPlaneIsWhereBothSpheresMeet) {
  Contact c;
  update_contact_geometry(c, Vec3(0, 0, 0), Vec3(70, 0, 0), 45, 35);
  EXPECT_NEAR(c.plane_a + c.plane_b, 70, 1e-12);
  EXPECT_NEAR(45 * 45 - c.plane_a * c.plane_a, 35 * 35 - c.plane_b * c.plane_b, 1e-9);
  EXPECT_NEAR(c.disk_area, M_PI * c.disk_radius2, 1e-9);
}

TEST(Volume, CompressedCellRaisesItsPressureAndRadiusAndKeepsItsVolume) {
  // A cell squeezed between two neighbours pushed toward it in the mud.
  test::Scene s;
  s.add({-70, -400, 0});
  s.add({0, -400, 0});
  s.add({70, -400, 0});
  s.cells.solid.assign(3, 1);
  s.cells.applied_force[0] = Vec3(6, 0, 0);
  s.cells.applied_force[2] = Vec3(-6, 0, 0);
  s.settle_contacts();
  const double vr = sphere_volume(40);
  for (int i = 0; i < 150 * 20; ++i) {
    s.step();
    ASSERT_GE(s.cells.radius[1], 40.0);
    ASSERT_LE(s.cells.radius[1], 80.0);
  }
  EXPECT_GT(s.cells.pressure[1], 0.0);
  EXPECT_GT(s.cells.radius[1], 40.5);
  EXPECT_GT(s.cells.pressure[1], s.cells.pressure[0]);  // the middle cell is squeezed most
  EXPECT_NEAR(s.cells.volume[1] / vr, 1.0, 0.05);       // volume stays near the rest volume
  EXPECT_LT(s.distance(0, 1), 80.0);
}

TEST(Volume, FreeCellKeepsItsRestRadius) {
  test::Scene s;
  s.add({0, -400, 0});
  s.step(500);
  EXPECT_DOUBLE_EQ(s.cells.radius[0], 40.0);
  EXPECT_DOUBLE_EQ(s.cells.pressure[0], 0.0);
}

TEST(Volume, GrowingCellFollowsItsRestRadius) {
  test::Scene s;
  s.add({0, -400, 0});
  s.cells.set_relative_volume(0, 2.0, s.params);
  EXPECT_NEAR(s.cells.rest_radius[0], 40 * std::cbrt(2.0), 1e-12);
  EXPECT_NEAR(s.cells.mass[0], 0.08, 1e-15);
  s.step(10);
  EXPECT_NEAR(s.cells.radius[0], 40 * std::cbrt(2.0), 1e-9);
}

}  // namespace
}  // namespace benthic
