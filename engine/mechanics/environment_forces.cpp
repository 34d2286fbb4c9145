#include "engine/mechanics/environment_forces.hpp"

#include <numbers>

namespace benthic {

void apply_water_forces(CellStore& cells, const WorldParams& params) {
  const auto& env = params.environment;
  const double drag_coefficient = 6.0 * std::numbers::pi * env.viscosity;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double y = cells.position[i].y();
    Vec3 f = Vec3::Zero();
    if (y > 0) f.y() += env.buoyancy * cells.mass[i];
    if (y >= 0) f -= drag_coefficient * cells.radius[i] * cells.velocity[i];
    if (env.delay_external_forces)
      cells.queued_force[i] = f;
    else
      cells.force[i] += f;
  }
}

void apply_ground_threshold(CellStore& cells, const WorldParams& params) {
  const double coefficient = params.environment.ground_threshold * std::numbers::pi;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells.position[i].y() >= 0) continue;
    const double threshold = coefficient * cells.radius[i] * cells.radius[i];
    Vec3& f = cells.force[i];
    const double magnitude = f.norm();
    if (magnitude <= threshold)
      f.setZero();
    else
      f *= (magnitude - threshold) / magnitude;
  }
}

void apply_angular_damping(CellStore& cells, const WorldParams& params) {
  for (std::size_t i = 0; i < cells.size(); ++i)
    cells.torque[i] -= params.environment.angular_damping * cells.angular_velocity[i];
}

}  // namespace benthic
