#include "engine/mechanics/integrator.hpp"

namespace benthic {
namespace {

// Turns an orientation by the rotation vector `turn` (axis times angle).
Quat rotated(const Quat& q, const Vec3& turn) {
  const double angle = turn.norm();
  if (angle <= 0) return q;
  return (Quat(Eigen::AngleAxisd(angle, turn / angle)) * q).normalized();
}

}  // namespace

void integrate(CellStore& cells, const WorldParams& params) {
  const double dt = params.simulation.dt;
  const double inertia_factor = params.mechanics.inertia_factor;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double m = cells.mass[i];
    const double inertia = inertia_factor * m * cells.rest_radius[i] * cells.rest_radius[i];
    if (cells.position[i].y() >= 0) {
      cells.velocity[i] += cells.force[i] * (dt / m);
      cells.position[i] += cells.velocity[i] * dt;
      cells.angular_velocity[i] += cells.torque[i] * (dt / inertia);
      cells.orientation[i] = rotated(cells.orientation[i], cells.angular_velocity[i] * dt);
    } else {
      cells.velocity[i].setZero();
      cells.position[i] += cells.force[i] * (dt * dt / m);
      cells.angular_velocity[i].setZero();
      cells.orientation[i] = rotated(cells.orientation[i], cells.torque[i] * (dt * dt / inertia));
    }
  }
}

}  // namespace benthic
