// The mechanical state of every cell, as structure-of-arrays in creation order (SPEC.md §3).
// The biology of the cells (energies, GRN, life cycle) lives beside it in the world layer and
// is compacted with the same keep mask.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "engine/core/ids.hpp"
#include "engine/core/vec.hpp"
#include "engine/core/world_params.hpp"

namespace benthic {

struct CellStore {
  std::vector<CellId> id;
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Quat> orientation;        // local frame -> world
  std::vector<double> relative_volume;  // v: 1, up to 2 while growing
  std::vector<double> rest_radius;      // R_r = R_b v^(1/3)
  std::vector<double> radius;           // R_d, the dynamic radius
  std::vector<double> previous_radius;  // R_d of the previous step (radius damping)
  std::vector<double> mass;             // 0.04 v
  std::vector<double> pressure;         // p = F_v / A, of the last physics step
  std::vector<double> volume;           // V with the contact caps removed
  std::vector<double> area;             // A (lags V by one contact update)
  std::vector<double> free_area;        // A minus the contact disks, >= 0 (light absorption)
  std::vector<Vec3> force;
  std::vector<Vec3> torque;
  std::vector<Vec3> queued_force;   // external forces of this step, applied next (2016)
  std::vector<std::uint8_t> solid;  // a solid cell accepts no new adhesion (SPEC 5.4)
  // A constant external force (scripted scenes and tests; always zero in the paper's world).
  std::vector<Vec3> applied_force;

  std::size_t size() const { return position.size(); }

  // Appends a cell at rest with identity orientation and R_d = R_r; returns its index.
  std::size_t add(CellId cell_id, const Vec3& at, double relative_vol, const WorldParams& params);
  // Sets the relative volume, and with it R_r and the mass (R_d is clamped to the new range).
  void set_relative_volume(std::size_t i, double v, const WorldParams& params);
  // Removes the cells whose keep flag is 0, keeping the others in order.
  void compact(const std::vector<std::uint8_t>& keep);

  // Calls f on every per-cell array, so that whole-store operations list the fields once.
  template <class F>
  void for_each_array(F&& f) {
    f(id), f(position), f(velocity), f(angular_velocity), f(orientation), f(relative_volume);
    f(rest_radius), f(radius), f(previous_radius), f(mass), f(pressure), f(volume), f(area);
    f(free_area), f(force), f(torque), f(queued_force), f(solid), f(applied_force);
  }
};

// Rest volume and rest area of a cell of rest radius r (inline: used per cell and per contact).
inline double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}
inline double sphere_area(double r) {
  return 4.0 * std::numbers::pi * r * r;
}

// Defined here, inline: a growing cell calls it at every step.
inline void CellStore::set_relative_volume(std::size_t i, double v, const WorldParams& params) {
  relative_volume[i] = v;
  rest_radius[i] = params.simulation.base_radius * std::cbrt(v);
  mass[i] = params.mechanics.mass_per_volume * v;
  radius[i] =
      std::clamp(radius[i], rest_radius[i], params.mechanics.max_radius_factor * rest_radius[i]);
}

}  // namespace benthic
