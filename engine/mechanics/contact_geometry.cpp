#include "engine/mechanics/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace benthic {

double plane_distance_from_larger(double d, double r_big, double r_small) {
  return 0.5 * (d + (r_big * r_big - r_small * r_small) / d);
}

void update_contact_geometry(Contact& c, const Vec3& pos_a, const Vec3& pos_b, double r_a,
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

double cap_height(double r, double m) {
  return std::clamp(r - m, 0.0, 2.0 * r);
}

double cap_volume(double r, double h) {
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}

double cap_area_loss(double h) {
  return std::numbers::pi * h * h;
}

}  // namespace benthic
