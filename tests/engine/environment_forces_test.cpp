// The sea and the ground (SPEC.md §2.4, §2.5): buoyancy, drag, the mud's threshold, and the two
// integrators.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/mechanics/environment_forces.hpp"
#include "engine/mechanics/integrator.hpp"
#include "scene.hpp"

namespace benthic {
namespace {

TEST(Water, FreeCellRisesAtTheTerminalSpeedOfBuoyancyAgainstDrag) {
  test::Scene s;
  s.add({0, 10, 0});
  s.step(150 * 5);
  const auto& env = s.params.environment;
  const double terminal = env.buoyancy * 0.04 / (6 * M_PI * env.viscosity * 40.0);
  EXPECT_NEAR(terminal, 1.061, 0.001);  // SPEC: about 1.06 per time unit
  EXPECT_NEAR(s.cells.velocity[0].y(), terminal, 1e-6);
  EXPECT_NEAR(s.cells.velocity[0].x(), 0.0, 1e-15);
}

TEST(Water, DelayedExternalForcesReachTheSameTerminalSpeed) {
  test::Scene s;
  s.params = world_params(Preset::original_2016);
  s.add({0, 10, 0});
  s.step(1);
  EXPECT_EQ(s.cells.velocity[0].y(), 0.0);  // buoyancy of step 1 acts at step 2
  s.step(150 * 5);
  EXPECT_NEAR(s.cells.velocity[0].y(), 1.061, 0.001);
}

TEST(Ground, ForceBelowTheThresholdDoesNotMoveACell) {
  test::Scene s;
  s.add({0, -300, 0});
  const double threshold = 0.0002 * M_PI * 40.0 * 40.0;
  s.cells.applied_force[0] = Vec3(0.99 * threshold, 0, 0);
  s.step(1000);
  EXPECT_EQ(s.cells.position[0], Vec3(0, -300, 0));
}

TEST(Ground, ForceAboveTheThresholdMovesByTheExcessWithoutInertia) {
  test::Scene s;
  s.add({0, -300, 0});
  const double threshold = 0.0002 * M_PI * 40.0 * 40.0;
  const double push = 3.0 * threshold;
  s.cells.applied_force[0] = Vec3(0, 0, push);
  const int steps = 100;
  s.step(steps);
  const double dt = s.params.simulation.dt;
  const double per_step = (push - threshold) * dt * dt / 0.04;
  EXPECT_NEAR(s.cells.position[0].z(), steps * per_step, 1e-9);
  EXPECT_EQ(s.cells.velocity[0], Vec3::Zero());  // no speed carried between steps
  // The moment the push stops, the cell stops.
  s.cells.applied_force[0].setZero();
  const Vec3 at = s.cells.position[0];
  s.step(10);
  EXPECT_EQ(s.cells.position[0], at);
}

TEST(Ground, OriginalRuleThresholdsOnlyExternalForces) {
  // 2016: the threshold sees the queued external forces only, so an applied force (external,
  // added with them) is thresholded too, but contact forces are not.
  test::Scene s;
  s.params = world_params(Preset::original_2016);
  s.add({0, -300, 0});
  s.add({65, -300, 0});
  s.cells.solid.assign(2, 1);
  s.settle_contacts();
  s.step(20);
  EXPECT_GT(s.distance(0, 1), 65.0 + 1e-6);  // collision forces below F_th still move them
}

TEST(Rotation, AngularVelocityDecaysUnderAngularDamping) {
  test::Scene s;
  s.params.environment.buoyancy = 0;
  s.add({0, 500, 0});
  s.cells.angular_velocity[0] = Vec3(0, 0, 1);
  s.step(1);
  const double inertia = 0.4 * 0.04 * 1600.0;
  const double dt = s.params.simulation.dt;
  EXPECT_NEAR(s.cells.angular_velocity[0].z(), 1.0 - 50.0 * dt / inertia, 1e-12);
  s.step(2000);
  EXPECT_LT(s.cells.angular_velocity[0].norm(), 1e-6);
  EXPECT_NEAR(s.cells.orientation[0].norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace benthic
