// The geometry of a contact between two spheres of dynamic radii R_a, R_b (SPEC.md §3.1, §3.2):
// the contact plane is the radical plane of the two spheres, at
//   m = (d + (R_big^2 - R_small^2) / d) / 2
// from the larger cell's centre; its disk has radius^2 rho^2 = R_big^2 - m^2.
#pragma once

#include "engine/core/vec.hpp"
#include "engine/mechanics/contact.hpp"

namespace benthic {

// Distances below this are treated as coincident centres (the normal then defaults to +y).
inline constexpr double kCoincidentDistance = 1e-9;

// The distance from the larger sphere's centre to the radical plane of two spheres whose centres
// are d apart.
double plane_distance_from_larger(double d, double r_big, double r_small);

// Recomputes normal, distance, plane distances and disk of a contact from the cells' centres
// and dynamic radii.
void update_contact_geometry(Contact& c, const Vec3& pos_a, const Vec3& pos_b, double r_a,
                             double r_b);

// The height of the cap of a sphere of radius r beyond a plane at distance m from its centre,
// clamped to [0, 2r].
double cap_height(double r, double m);
// Volume and surface area of a spherical cap of height h on a sphere of radius r.
double cap_volume(double r, double h);
// The area the cap removes from the membrane minus the flat disk that replaces it: pi h^2.
double cap_area_loss(double h);

}  // namespace benthic
