#include "engine/mechanics/volume.hpp"

#include <algorithm>

#include "engine/mechanics/contact_geometry.hpp"

namespace benthic {

void compute_areas(CellStore& cells, const std::vector<Contact>& contacts,
                   const WorldParams& params) {
  const std::size_t n = cells.size();
  for (std::size_t i = 0; i < n; ++i) cells.area[i] = sphere_area(cells.radius[i]);
  for (const Contact& c : contacts) {
    cells.area[c.a] -= cap_area_loss(cap_height(cells.radius[c.a], c.plane_a));
    cells.area[c.b] -= cap_area_loss(cap_height(cells.radius[c.b], c.plane_b));
  }
  const double min_a = params.mechanics.min_area_fraction;
  for (std::size_t i = 0; i < n; ++i)
    cells.area[i] = std::max(cells.area[i], min_a * sphere_area(cells.rest_radius[i]));
}

void update_pressures_and_radii(CellStore& cells, const WorldParams& params) {
  const auto& m = params.mechanics;
  const double dt = params.simulation.dt;
  const bool spring_to_base = m.radius_damping_mode == RadiusDamping::spring_to_base;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double rest = cells.rest_radius[i];
    const double f_v = m.incompressibility * (sphere_volume(rest) - cells.volume[i]);
    const double f_a = m.membrane_stiffness * (cells.area[i] - sphere_area(rest));
    cells.pressure[i] = f_v / cells.area[i];
    const double r = cells.radius[i];
    // paper: a true damping of dR/dt; 2016: the "previous" radius stays the base radius, so the
    // term pulls the radius toward it like a spring.
    const double r_prev = spring_to_base ? params.simulation.base_radius : cells.previous_radius[i];
    const double next = r + dt * dt * (f_v - f_a - m.radius_damping * (r - r_prev) / dt);
    cells.previous_radius[i] = r;
    cells.radius[i] = std::clamp(next, rest, m.max_radius_factor * rest);
  }
}

}  // namespace benthic
