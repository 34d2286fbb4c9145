// The forces of one contact (SPEC.md §3.2, §3.3, §5.4), written once for a lane type T: double
// for one contact, DoublePair for two at once. The geometry update, the collision push, the
// anchors' slide onto the contact plane, the bond's spring-damper with sliding, and the cap
// volumes of the measure.
// The kernel reads its inputs and returns its outputs; contact_forces.cpp gathers the inputs
// and applies the outputs to the cells in contact order, so that every per-cell sum keeps its
// order. Branches of the scalar code are selects here: both sides are computed in every lane
// and the lane's own condition picks one, which gives the scalar code's value (an operation
// whose result is not picked cannot change anything, floating-point exceptions are not trapped).
// Every expression repeats the operations of the Eigen code it replaced in the same order
// (see engine/core/lane_vec.hpp); tests/engine/world_state_golden_test.cpp guards the bits.
#pragma once

#include <numbers>

#include "engine/core/lane_vec.hpp"
#include "engine/mechanics/contact_geometry.hpp"

namespace benthic {

// The constants of the contact forces, taken from WorldParams once per step.
struct ContactConstants {
  double collision_factor;
  double collision_damping;
  double min_anchor_depth;
  double bond_reach;
  double max_bond_length;
  double bond_strength;
  double damping_ratio;
  double dt;
};

template <class T>
struct ContactInput {
  Vec3Of<T> position_a, position_b;
  T radius_a, radius_b;
  T mass_a, mass_b;
  T pressure_a, pressure_b;
  Vec3Of<T> relative_velocity;  // v_b - v_a, read only with collision damping
  QuatOf<T> orientation_a, orientation_b;
  T alpha;  // the contact's new adhesion coefficient
  Vec3Of<T> anchor_dir_a, anchor_dir_b;
  T anchor_depth_a, anchor_depth_b, elongation;
};

template <class T>
struct ContactOutput {
  ContactGeometryOf<T> geometry;  // the contact's new geometry
  T cap_volume_a, cap_volume_b;   // removed from V_a, V_b by the measure
  Vec3Of<T> push;                 // subtracted from F_a, added to F_b
  Vec3Of<T> bond;                 // added to F_a, subtracted from F_b (when alpha > 0)
  Vec3Of<T> torque_a, torque_b;   // added to T_a, subtracted from T_b (when alpha > 0)
  // The contact's new state.
  Vec3Of<T> anchor_dir_a, anchor_dir_b;
  T anchor_depth_a, anchor_depth_b, elongation, adhesion_area;
};

// Moves an anchor inward when the cells press together (SPEC 3.3): the anchor direction, in
// world coordinates, is cast onto the contact plane at `plane` along `normal`; when the hit is
// deeper than the minimum and hit - reach is less than the stored depth, the anchor's depth
// becomes hit - reach (the 2016 code's rule, both presets). Anchors thus only move inward, and a
// resting bond stays stretched by twice the reach, so adhering cells keep pulling together
// until the collision force balances the bond (two sister cells in the ground creep from a
// centre distance of about 44 to 34 in 1000 steps, as in the 2016 program).
template <class T>
T slid_anchor_depth(const Vec3Of<T>& dir_world, const Vec3Of<T>& normal, const T& plane, T depth,
                    const ContactConstants& k) {
  const T min_depth(k.min_anchor_depth);
  const T cosine = dot(dir_world, normal);
  const T hit = plane / cosine;
  const T reached = hit - T(k.bond_reach);
  const auto moves = both(both(T(0.0) < cosine, min_depth < hit), reached < depth);
  depth = select(moves, reached, depth);
  return max_of(depth, min_depth);
}

// An anchor rewritten to sit at the world point `at`: its depth and local direction (unchanged
// when the depth is 0).
template <class T>
void place_anchor(const Vec3Of<T>& at, const Vec3Of<T>& centre, const QuatOf<T>& orientation,
                  Vec3Of<T>& dir_local, T& depth) {
  const Vec3Of<T> arm = at - centre;
  depth = norm(arm);
  dir_local = select(T(0.0) < depth, rotate(conjugate(orientation), arm / depth), dir_local);
}

template <class T, bool kDamped>
[[gnu::always_inline]] inline ContactOutput<T> contact_kernel(const ContactInput<T>& in,
                                                              const ContactConstants& k) {
  ContactOutput<T> out;
  out.geometry = contact_geometry_of(in.position_a, in.position_b, in.radius_a, in.radius_b);
  const ContactGeometryOf<T>& g = out.geometry;
  out.cap_volume_a = cap_volume(in.radius_a, cap_height(in.radius_a, g.plane_a));
  out.cap_volume_b = cap_volume(in.radius_b, cap_height(in.radius_b, g.plane_b));
  // Collision: pressures of the previous step push the cells apart along the line of centres.
  const T push_a = max_of(T(0.0), in.pressure_a);
  const T push_b = max_of(T(0.0), in.pressure_b);
  T push = T(k.collision_factor) * g.disk_area * (push_a + push_b);
  if constexpr (kDamped) push = push - T(k.collision_damping) * dot(in.relative_velocity, g.normal);
  out.push = push * g.normal;

  // Anchors move inward as the cells press together, on every contact (alpha = 0 included).
  const Vec3Of<T> dir_a = rotate(in.orientation_a, in.anchor_dir_a);
  const Vec3Of<T> dir_b = rotate(in.orientation_b, in.anchor_dir_b);
  T depth_a = slid_anchor_depth(dir_a, g.normal, g.plane_a, in.anchor_depth_a, k);
  T depth_b = slid_anchor_depth(dir_b, -g.normal, g.plane_b, in.anchor_depth_b, k);

  // The bond: a zero-rest-length spring-damper between the anchor points.
  Vec3Of<T> arm_a = dir_a * depth_a;
  Vec3Of<T> arm_b = dir_b * depth_b;
  const Vec3Of<T> span = (in.position_b + arm_b) - (in.position_a + arm_a);
  T e = norm(span);
  // A_adh: the disk area as if the centres were (d_a + d_b) apart; taken before any slide.
  const T r_big = max_of(in.radius_a, in.radius_b);
  const T r_small = min_of(in.radius_a, in.radius_b);
  const T anchored = depth_a + depth_b;
  const T m_adh = plane_distance_from_larger(anchored, r_big, r_small);
  out.adhesion_area = max_of(T(0.0), T(std::numbers::pi) * (r_big * r_big - m_adh * m_adh));

  const Vec3Of<T> direction = select(T(0.0) < e, span / e, g.normal);
  // Sliding: both anchors move toward each other until the bond is at its maximum length. The
  // stored directions and depths are rewritten; the torque arms keep the old directions with
  // the new depths (as the 2016 code did).
  const T max_length(k.max_bond_length);
  const auto slides = max_length < e;
  Vec3Of<T> slid_dir_a = in.anchor_dir_a, slid_dir_b = in.anchor_dir_b;
  T slid_depth_a = depth_a, slid_depth_b = depth_b;
  {
    const T excess = T(0.5) * (e - max_length);
    const Vec3Of<T> new_a = (in.position_a + arm_a) + excess * direction;
    const Vec3Of<T> new_b = (in.position_b + arm_b) - excess * direction;
    const Vec3Of<T> old_dir_a = arm_a / depth_a, old_dir_b = arm_b / depth_b;
    place_anchor(new_a, in.position_a, in.orientation_a, slid_dir_a, slid_depth_a);
    place_anchor(new_b, in.position_b, in.orientation_b, slid_dir_b, slid_depth_b);
    arm_a = select(slides, old_dir_a * slid_depth_a, arm_a);
    arm_b = select(slides, old_dir_b * slid_depth_b, arm_b);
  }
  out.anchor_dir_a = select(slides, slid_dir_a, in.anchor_dir_a);
  out.anchor_dir_b = select(slides, slid_dir_b, in.anchor_dir_b);
  out.anchor_depth_a = select(slides, slid_depth_a, depth_a);
  out.anchor_depth_b = select(slides, slid_depth_b, depth_b);
  e = select(slides, max_length, e);

  const T de_dt = (e - in.elongation) / T(k.dt);
  out.elongation = e;
  // The spring-damper (applied by the caller only where alpha > 0).
  const T stiffness = out.adhesion_area * in.alpha * T(k.bond_strength);
  const T damping = T(k.damping_ratio) * T(2.0) * sqrt_of((in.mass_a + in.mass_b) * stiffness);
  out.bond = (T(0.5) * (stiffness * e + damping * de_dt)) * direction;
  out.torque_a = cross(arm_a, out.bond);
  out.torque_b = cross(arm_b, out.bond);
  return out;
}

}  // namespace benthic
