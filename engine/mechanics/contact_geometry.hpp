// The geometry of a contact between two spheres of dynamic radii R_a, R_b (SPEC.md §3.1, §3.2):
// the contact plane is the radical plane of the two spheres, at
//   m = (d + (R_big^2 - R_small^2) / d) / 2
// from the larger cell's centre; its disk has radius^2 rho^2 = R_big^2 - m^2.
// Written for a lane type T (see engine/core/lane_vec.hpp) so that the contact loop computes two
// contacts at once; the double versions below are the same code.
#pragma once

#include <numbers>

#include "engine/core/lane_vec.hpp"
#include "engine/core/vec.hpp"
#include "engine/mechanics/contact.hpp"

namespace benthic {

// Distances below this are treated as coincident centres (the normal then defaults to +y).
inline constexpr double kCoincidentDistance = 1e-9;

// These run per contact several times a step: defined here so that they inline.

// The distance from the larger sphere's centre to the radical plane of two spheres whose centres
// are d apart.
template <class T>
T plane_distance_from_larger(const T& d, const T& r_big, const T& r_small) {
  return T(0.5) * (d + (r_big * r_big - r_small * r_small) / d);
}

template <class T>
struct ContactGeometryOf {
  Vec3Of<T> normal;  // unit vector from a's centre toward b's
  T distance, plane_a, plane_b, disk_radius2, disk_area;
};

// Normal, distance, plane distances and disk of a contact from the cells' centres and radii.
template <class T>
ContactGeometryOf<T> contact_geometry_of(const Vec3Of<T>& pos_a, const Vec3Of<T>& pos_b,
                                         const T& r_a, const T& r_b) {
  ContactGeometryOf<T> g;
  const Vec3Of<T> delta = pos_b - pos_a;
  const T d = norm(delta);
  const auto coincident = d < T(kCoincidentDistance);
  g.distance = select(coincident, T(kCoincidentDistance), d);
  g.normal = select(coincident, Vec3Of<T>{T(0.0), T(1.0), T(0.0)}, delta / d);
  const auto a_larger = r_b <= r_a;  // r_a >= r_b
  const T r_big = select(a_larger, r_a, r_b), r_small = select(a_larger, r_b, r_a);
  const T plane_big = plane_distance_from_larger(g.distance, r_big, r_small);
  const T plane_small = g.distance - plane_big;
  g.plane_a = select(a_larger, plane_big, plane_small);
  g.plane_b = select(a_larger, plane_small, plane_big);
  g.disk_radius2 = r_big * r_big - plane_big * plane_big;
  g.disk_area = select(T(0.0) < g.disk_radius2, T(std::numbers::pi) * g.disk_radius2, T(0.0));
  return g;
}

// Writes lane l of a geometry into a contact.
template <class T>
void store_geometry(const ContactGeometryOf<T>& g, int l, Contact& c) {
  c.normal = lane_vec(g.normal, l);
  c.distance = lane(g.distance, l);
  c.plane_a = lane(g.plane_a, l);
  c.plane_b = lane(g.plane_b, l);
  c.disk_radius2 = lane(g.disk_radius2, l);
  c.disk_area = lane(g.disk_area, l);
}

// Recomputes normal, distance, plane distances and disk of a contact from the cells' centres
// and dynamic radii.
inline void update_contact_geometry(Contact& c, const Vec3& pos_a, const Vec3& pos_b, double r_a,
                                    double r_b) {
  const auto of = [](const Vec3& v) { return Vec3Of<double>{v.x(), v.y(), v.z()}; };
  store_geometry(contact_geometry_of(of(pos_a), of(pos_b), r_a, r_b), 0, c);
}

// The height of the cap of a sphere of radius r beyond a plane at distance m from its centre,
// clamped to [0, 2r] (std::clamp(r - m, 0, 2r), which libstdc++ computes as min(max(.)).
template <class T>
T cap_height(const T& r, const T& m) {
  return min_of(max_of(r - m, T(0.0)), T(2.0) * r);
}
// Volume and surface area of a spherical cap of height h on a sphere of radius r.
template <class T>
T cap_volume(const T& r, const T& h) {
  return T(std::numbers::pi) * h * h * (T(3.0) * r - h) / T(3.0);
}
// The area the cap removes from the membrane minus the flat disk that replaces it: pi h^2.
inline double cap_area_loss(double h) {
  return std::numbers::pi * h * h;
}

}  // namespace benthic
