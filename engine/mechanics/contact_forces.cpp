#include "engine/mechanics/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/mechanics/contact_geometry.hpp"

namespace benthic {
namespace {

// Moves an anchor inward when the cells press together (SPEC 3.3): the anchor direction, in
// world coordinates, is cast onto the contact plane at `plane` along `normal`; when the hit is
// deeper than the minimum and within the reach of the anchor (hit - reach < depth), the anchor
// moves in to the hit, never out. Our reading of SPEC's rule, chosen so that "anchors only move
// inward": moving to the hit when it lies up to `reach` outside would let anchors follow a
// receding plane and no bond would ever stretch; moving to hit - reach would leave every resting
// bond stretched by 2 and collapse adhering pairs to half their diameter.
void slide_anchor_onto_plane(const Vec3& dir_world, const Vec3& normal, double plane, double& depth,
                             const AdhesionParams& p) {
  const double cosine = dir_world.dot(normal);
  if (cosine > 0) {
    const double hit = plane / cosine;
    if (hit > p.min_anchor_depth && hit - p.bond_reach < depth) depth = std::min(depth, hit);
  }
  depth = std::max(depth, p.min_anchor_depth);
}

// Rewrites an anchor (local direction, depth) so that it sits at the world point `at`.
void set_anchor(const Vec3& at, const Vec3& centre, const Quat& orientation, Vec3& dir_local,
                double& depth) {
  const Vec3 arm = at - centre;
  depth = arm.norm();
  if (depth > 0) dir_local = orientation.conjugate() * (arm / depth);
}

}  // namespace

double adhesion_coefficient(bool solid_a, bool solid_b, bool was_real_adhesion) {
  const double answer_a = (!solid_a || was_real_adhesion) ? 1.0 : 0.0;
  const double answer_b = (!solid_b || was_real_adhesion) ? 1.0 : 0.0;
  return std::min(answer_a, answer_b);
}

void init_anchors(Contact& c, const CellStore& cells) {
  c.anchor_dir_a = cells.orientation[c.a].conjugate() * c.normal;
  c.anchor_dir_b = cells.orientation[c.b].conjugate() * (-c.normal);
  c.anchor_depth_a = c.plane_a;
  c.anchor_depth_b = c.plane_b;
  c.elongation = 0;
}

namespace {

// The contact loop; with kMeasure it also computes what compute_volumes(with_area = false) and
// compute_free_areas would compute right after it (see apply_contact_forces_and_measure).
template <bool kMeasure>
void contact_forces(CellStore& cells, std::vector<Contact>& contacts, const WorldParams& params) {
  const auto& mech = params.mechanics;
  const auto& adh = params.adhesion;
  const double dt = params.world.dt;
  const std::size_t n = cells.size();
  if constexpr (kMeasure) {
    for (std::size_t i = 0; i < n; ++i) {
      cells.volume[i] = sphere_volume(cells.radius[i]);
      cells.free_area[i] = cells.area[i];
    }
  }
  // The geometry first, in a loop of its own: it reads only positions and radii, which the
  // loop below does not change, and its chain of a square root and divisions per contact
  // overlaps across contacts here instead of stalling the loop below.
  for (Contact& c : contacts)
    update_contact_geometry(c, cells.position[c.a], cells.position[c.b], cells.radius[c.a],
                            cells.radius[c.b]);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    Contact& c = contacts[k];
    const std::uint32_t a = c.a, b = c.b;
    if (c.disk_radius2 <= 0) continue;  // the cells came apart: the contact (and bond) ends
    if constexpr (kMeasure) {
      // compute_volumes and compute_free_areas over the kept contacts, in contact order: the
      // planes, disk and radii they read are final here (nothing below changes them).
      const double ha = cap_height(cells.radius[a], c.plane_a);
      const double hb = cap_height(cells.radius[b], c.plane_b);
      cells.volume[a] -= cap_volume(cells.radius[a], ha);
      cells.volume[b] -= cap_volume(cells.radius[b], hb);
      cells.free_area[a] -= c.disk_area;
      cells.free_area[b] -= c.disk_area;
    }

    const bool was_real = c.alpha > adh.real_threshold;
    c.alpha = adhesion_coefficient(cells.solid[a], cells.solid[b], was_real);

    // Collision: pressures of the previous step push the cells apart along the line of centres.
    const double push_a = std::max(0.0, cells.pressure[a]);
    const double push_b = std::max(0.0, cells.pressure[b]);
    double push = mech.collision_factor * c.disk_area * (push_a + push_b);
    if (mech.collision_damping > 0)
      push -= mech.collision_damping * (cells.velocity[b] - cells.velocity[a]).dot(c.normal);
    cells.force[a] -= push * c.normal;
    cells.force[b] += push * c.normal;

    // Anchors move inward as the cells press together, on every contact (alpha = 0 included).
    const Quat& qa = cells.orientation[a];
    const Quat& qb = cells.orientation[b];
    // The anchor directions in world coordinates, rotated once for the slide and the arms.
    const Vec3 dir_a = qa * c.anchor_dir_a;
    const Vec3 dir_b = qb * c.anchor_dir_b;
    slide_anchor_onto_plane(dir_a, c.normal, c.plane_a, c.anchor_depth_a, adh);
    slide_anchor_onto_plane(dir_b, -c.normal, c.plane_b, c.anchor_depth_b, adh);

    // The bond: a zero-rest-length spring-damper between the anchor points.
    Vec3 arm_a = dir_a * c.anchor_depth_a;
    Vec3 arm_b = dir_b * c.anchor_depth_b;
    Vec3 span = (cells.position[b] + arm_b) - (cells.position[a] + arm_a);
    double e = span.norm();
    // A_adh: the disk area as if the centres were (d_a + d_b) apart; taken before any slide.
    const double r_big = std::max(cells.radius[a], cells.radius[b]);
    const double r_small = std::min(cells.radius[a], cells.radius[b]);
    const double anchored = c.anchor_depth_a + c.anchor_depth_b;
    const double m_adh = plane_distance_from_larger(anchored, r_big, r_small);
    c.adhesion_area = std::max(0.0, std::numbers::pi * (r_big * r_big - m_adh * m_adh));

    const Vec3 direction = e > 0 ? Vec3(span / e) : c.normal;
    if (e > adh.max_bond_length) {
      // Sliding: both anchors move toward each other until the bond is at its maximum length.
      // The stored directions and depths are rewritten; the torque arms below keep the old
      // directions with the new depths (as the 2016 code did).
      const double excess = 0.5 * (e - adh.max_bond_length);
      const Vec3 new_a = cells.position[a] + arm_a + excess * direction;
      const Vec3 new_b = cells.position[b] + arm_b - excess * direction;
      const Vec3 old_dir_a = arm_a / c.anchor_depth_a, old_dir_b = arm_b / c.anchor_depth_b;
      set_anchor(new_a, cells.position[a], qa, c.anchor_dir_a, c.anchor_depth_a);
      set_anchor(new_b, cells.position[b], qb, c.anchor_dir_b, c.anchor_depth_b);
      arm_a = old_dir_a * c.anchor_depth_a;
      arm_b = old_dir_b * c.anchor_depth_b;
      e = adh.max_bond_length;
    }
    const double de_dt = (e - c.elongation) / dt;
    c.elongation = e;
    if (c.alpha > 0) {
      const double k = c.adhesion_area * c.alpha * adh.bond_strength;
      const double damping =
          adh.damping_ratio * 2.0 * std::sqrt((cells.mass[a] + cells.mass[b]) * k);
      const Vec3 f = 0.5 * (k * e + damping * de_dt) * direction;
      cells.force[a] += f;
      cells.force[b] -= f;
      cells.torque[a] += arm_a.cross(f);
      cells.torque[b] -= arm_b.cross(f);
    }
    if (kept != k) contacts[kept] = c;
    ++kept;
  }
  contacts.resize(kept);
  if constexpr (kMeasure) {
    const double min_v = params.mechanics.min_volume_fraction;
    for (std::size_t i = 0; i < n; ++i) {
      cells.volume[i] = std::max(cells.volume[i], min_v * sphere_volume(cells.rest_radius[i]));
      cells.free_area[i] = std::max(cells.free_area[i], 0.0);
    }
  }
}

}  // namespace

void apply_contact_forces(CellStore& cells, std::vector<Contact>& contacts,
                          const WorldParams& params) {
  contact_forces<false>(cells, contacts, params);
}

void apply_contact_forces_and_measure(CellStore& cells, std::vector<Contact>& contacts,
                                      const WorldParams& params) {
  contact_forces<true>(cells, contacts, params);
}

}  // namespace benthic
