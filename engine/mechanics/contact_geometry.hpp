// The geometry of a contact between two spheres of dynamic radii R_a, R_b (SPEC.md §3.1, §3.2):
// the contact plane is the radical plane of the two spheres, at
//   m = (d + (R_big^2 - R_small^2) / d) / 2
// from the larger cell's centre; its disk has radius^2 rho^2 = R_big^2 - m^2.
#pragma once

#include <algorithm>
#include <numbers>

#include "engine/core/vec.hpp"
#include "engine/mechanics/contact.hpp"

namespace benthic {

// Distances below this are treated as coincident centres (the normal then defaults to +y).
inline constexpr double kCoincidentDistance = 1e-9;

// These run per contact several times a step: defined here so that they inline.

// The distance from the larger sphere's centre to the radical plane of two spheres whose centres
// are d apart.
inline double plane_distance_from_larger(double d, double r_big, double r_small) {
  return 0.5 * (d + (r_big * r_big - r_small * r_small) / d);
}

// Recomputes normal, distance, plane distances and disk of a contact from the cells' centres
// and dynamic radii.
inline void update_contact_geometry(Contact& c, const Vec3& pos_a, const Vec3& pos_b, double r_a,
                                    double r_b) {
  Vec3 delta = pos_b - pos_a;
  double d = delta.norm();
  if (d < kCoincidentDistance) {
    d = kCoincidentDistance;
    c.normal = Vec3::UnitY();
  } else {
    c.normal = delta / d;
  }
  c.distance = d;
  if (r_a >= r_b) {
    c.plane_a = plane_distance_from_larger(d, r_a, r_b);
    c.plane_b = d - c.plane_a;
    c.disk_radius2 = r_a * r_a - c.plane_a * c.plane_a;
  } else {
    c.plane_b = plane_distance_from_larger(d, r_b, r_a);
    c.plane_a = d - c.plane_b;
    c.disk_radius2 = r_b * r_b - c.plane_b * c.plane_b;
  }
  c.disk_area = c.disk_radius2 > 0 ? std::numbers::pi * c.disk_radius2 : 0.0;
}

// The height of the cap of a sphere of radius r beyond a plane at distance m from its centre,
// clamped to [0, 2r].
inline double cap_height(double r, double m) {
  return std::clamp(r - m, 0.0, 2.0 * r);
}
// Volume and surface area of a spherical cap of height h on a sphere of radius r.
inline double cap_volume(double r, double h) {
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}
// The area the cap removes from the membrane minus the flat disk that replaces it: pi h^2.
inline double cap_area_loss(double h) {
  return std::numbers::pi * h * h;
}

}  // namespace benthic
