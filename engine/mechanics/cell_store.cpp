#include "engine/mechanics/cell_store.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/compact.hpp"

namespace benthic {

std::size_t CellStore::add(CellId cell_id, const Vec3& at, double relative_vol,
                           const WorldParams& params) {
  const double rest = params.simulation.base_radius * std::cbrt(relative_vol);
  id.push_back(cell_id);
  position.push_back(at);
  velocity.push_back(Vec3::Zero());
  angular_velocity.push_back(Vec3::Zero());
  orientation.push_back(Quat::Identity());
  relative_volume.push_back(relative_vol);
  rest_radius.push_back(rest);
  radius.push_back(rest);
  previous_radius.push_back(rest);
  mass.push_back(params.mechanics.mass_per_volume * relative_vol);
  pressure.push_back(0.0);
  volume.push_back(sphere_volume(rest));
  area.push_back(sphere_area(rest));
  free_area.push_back(sphere_area(rest));
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  queued_force.push_back(Vec3::Zero());
  solid.push_back(0);
  applied_force.push_back(Vec3::Zero());
  return size() - 1;
}

void CellStore::compact(const std::vector<std::uint8_t>& keep) {
  for_each_array([&](auto& values) { benthic::compact(values, keep); });
}

}  // namespace benthic
