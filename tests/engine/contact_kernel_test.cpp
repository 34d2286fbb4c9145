// The lane-generic contact code (engine/core/lane_vec.hpp, engine/mechanics/contact_geometry.hpp,
// engine/mechanics/contact_kernel.hpp): the vector operations give Eigen's bits, and each lane of
// the two-contact (DoublePair) geometry and kernel gives the bits of the one-contact (double)
// code, so that processing contacts two at a time cannot change a simulation. Then a physics
// check of the collision damping. Inputs come from fixed seeds; the two lanes always hold
// different contacts, so that a lane read from the other lane shows.
#include "engine/mechanics/contact_kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bit_pattern.hpp"
#include "engine/core/lane_vec.hpp"
#include "engine/core/world_params.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/mechanics/contact_geometry.hpp"

namespace benthic {
namespace {

// Counts bit mismatches; reports the first few in full (the rest would only flood the log).
struct BitChecker {
  int checks = 0;
  int failures = 0;

  void same(const std::string& what, int lane, double got, double want, int item) {
    ++checks;
    if (bits(got) == bits(want)) return;
    if (++failures <= 20)
      ADD_FAILURE() << what << " (item " << item << ", lane " << lane << "): got " << describe(got)
                    << ", want " << describe(want);
  }
  void same(const std::string& what, int lane, const Vec3& got, const Vec3& want, int item) {
    for (int i = 0; i < 3; ++i)
      same(what + "[" + std::to_string(i) + "]", lane, got[i], want[i], item);
  }
};

Vec3 random_vec(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  const double x = u(rng), y = u(rng), z = u(rng);
  return {x, y, z};
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const double x = g(rng), y = g(rng), z = g(rng);
    const Vec3 v(x, y, z);
    if (v.norm() > 1e-3) return v.normalized();
  }
}

Quat random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  const double w = g(rng), x = g(rng), y = g(rng), z = g(rng);
  Quat q(w, x, y, z);
  q.normalize();
  return q;
}

// ---- a. lane_vec.hpp against Eigen ----------------------------------------------------------

// Vectors that exercise signed zeros (equal products in a cross product give +0, never -0) and
// exact cancellation, besides the random ones.
std::vector<std::array<Vec3, 2>> special_vector_pairs() {
  const Vec3 a(3.0, -1.5, 0.25), b(-0.0, 0.0, -0.0);
  return {{Vec3::Zero(), Vec3::Zero()},
          {b, a},
          {a, a},
          {a, -a},
          {a, 2.0 * a},
          {Vec3::UnitX(), Vec3::UnitY()},
          {Vec3::UnitY(), Vec3::UnitX()},
          {Vec3(1, 1, 1), Vec3(1, 1, 1)},
          {Vec3(1e-300, 1e-300, 1e-300), Vec3(1e300, -1e300, 1e-10)},
          {Vec3(1e200, 1e200, 0), Vec3(1e200, 0, 1e200)}};  // overflows to inf and NaN
}

// For `count` items: Eigen's a.dot(b), a.norm(), a.cross(b), q * a and q.conjugate() * a against
// the lane_vec.hpp operations of T, item k in lane k % lanes.
template <class T>
void check_lane_vec_against_eigen(int count, BitChecker& check) {
  constexpr int kLanes = Lanes<T>::count;
  std::mt19937_64 rng(7 + kLanes);
  const auto specials = special_vector_pairs();
  std::array<Vec3, kLanes> a, b;
  std::array<Quat, kLanes> q;
  for (int item = 0; item < count; item += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const int k = item + l;
      if (k < 2 * static_cast<int>(specials.size())) {
        // The special pairs first.
        const auto& pair = specials[k % specials.size()];
        a[l] = pair[0];
        b[l] = pair[1];
      } else {
        a[l] = random_vec(rng, k % 3 == 0 ? 1.0 : 100.0);
        b[l] = random_vec(rng, 50.0);
      }
      q[l] = k % 7 == 0 ? Quat::Identity() : random_rotation(rng);
    }
    if constexpr (kLanes == 2) {
      if ((item / 2) % 2 == 1) std::swap(a[0], b[1]);  // mixes specials across the lanes
    }
    const Vec3Of<T> va = gather_vec<T>([&](int l) -> const Vec3& { return a[l]; });
    const Vec3Of<T> vb = gather_vec<T>([&](int l) -> const Vec3& { return b[l]; });
    const QuatOf<T> vq = gather_quat<T>([&](int l) -> const Quat& { return q[l]; });
    const T d = dot(va, vb), n = norm(va);
    const Vec3Of<T> c = cross(va, vb), r = rotate(vq, va), rc = rotate(conjugate(vq), va);
    for (int l = 0; l < kLanes; ++l) {
      const int k = item + l;
      check.same("gather_vec/lane_vec", l, lane_vec(va, l), a[l], k);
      check.same("gather_quat w", l, lane(vq.w, l), q[l].w(), k);
      check.same("gather_quat vec", l, lane_vec(vq.vec, l), q[l].vec(), k);
      check.same("dot", l, lane(d, l), a[l].dot(b[l]), k);
      check.same("norm", l, lane(n, l), a[l].norm(), k);
      check.same("cross", l, lane_vec(c, l), a[l].cross(b[l]), k);
      check.same("rotate", l, lane_vec(r, l), q[l] * a[l], k);
      check.same("rotate(conjugate)", l, lane_vec(rc, l), q[l].conjugate() * a[l], k);
    }
  }
}

TEST(LaneVec, DoubleOperationsGiveEigensBits) {
  BitChecker check;
  check_lane_vec_against_eigen<double>(2000, check);
  EXPECT_EQ(check.failures, 0);
  EXPECT_EQ(check.checks, 2000 * 18);  // 18 numbers per item
}

TEST(LaneVec, EachLaneOfDoublePairOperationsGivesEigensBits) {
  BitChecker check;
  check_lane_vec_against_eigen<DoublePair>(4000, check);
  EXPECT_EQ(check.failures, 0);
  EXPECT_EQ(check.checks, 4000 * 18);
}

// ---- b. contact_geometry_of<DoublePair> against update_contact_geometry ----------------------

enum class PairKind { a_larger, b_larger, equal_radii, coincident, apart, count };

struct CellPair {
  Vec3 pos_a, pos_b;
  double r_a, r_b;
};

CellPair random_cell_pair(std::mt19937_64& rng, PairKind kind) {
  std::uniform_real_distribution<double> radius(5.0, 40.0), unit(0.0, 1.0);
  CellPair p;
  p.pos_a = random_vec(rng, 500.0);
  p.r_a = radius(rng);
  p.r_b = radius(rng);
  if (kind == PairKind::a_larger && p.r_a < p.r_b) std::swap(p.r_a, p.r_b);
  if (kind == PairKind::b_larger && p.r_a > p.r_b) std::swap(p.r_a, p.r_b);
  if (kind == PairKind::equal_radii) p.r_b = p.r_a;
  const double sum = p.r_a + p.r_b;
  double d = 0;
  switch (kind) {
    case PairKind::coincident:
      // Below kCoincidentDistance, exactly 0 included (then delta / d is 0 / 0, not picked).
      d = unit(rng) < 0.25 ? 0.0 : unit(rng) * 0.99 * kCoincidentDistance;
      break;
    case PairKind::apart:
      d = sum * (1.0 + 0.5 * unit(rng));
      break;
    default:
      d = sum * (0.3 + 0.7 * unit(rng));  // overlapping (a few may be apart when radii differ)
  }
  p.pos_b = p.pos_a + d * random_unit(rng);
  return p;
}

TEST(ContactGeometry, EachLaneOfDoublePairGivesTheScalarBits) {
  constexpr int kKinds = static_cast<int>(PairKind::count);
  std::mt19937_64 rng(31);
  BitChecker check;
  int a_larger = 0, b_larger = 0, equal = 0, coincident = 0, apart = 0, touching = 0;
  for (int item = 0; item < 4000; ++item) {
    // Every combination of kinds in the two lanes.
    const PairKind kinds[2] = {static_cast<PairKind>(item % kKinds),
                               static_cast<PairKind>((item / kKinds) % kKinds)};
    const CellPair p[2] = {random_cell_pair(rng, kinds[0]), random_cell_pair(rng, kinds[1])};
    const auto g = contact_geometry_of<DoublePair>(
        gather_vec<DoublePair>([&](int l) -> const Vec3& { return p[l].pos_a; }),
        gather_vec<DoublePair>([&](int l) -> const Vec3& { return p[l].pos_b; }),
        DoublePair(p[0].r_a, p[1].r_a), DoublePair(p[0].r_b, p[1].r_b));
    for (int l = 0; l < 2; ++l) {
      Contact scalar, pair;
      update_contact_geometry(scalar, p[l].pos_a, p[l].pos_b, p[l].r_a, p[l].r_b);
      store_geometry(g, l, pair);
      check.same("normal", l, pair.normal, scalar.normal, item);
      check.same("distance", l, pair.distance, scalar.distance, item);
      check.same("plane_a", l, pair.plane_a, scalar.plane_a, item);
      check.same("plane_b", l, pair.plane_b, scalar.plane_b, item);
      check.same("disk_radius2", l, pair.disk_radius2, scalar.disk_radius2, item);
      check.same("disk_area", l, pair.disk_area, scalar.disk_area, item);
      // The cases, as the scalar code saw them.
      const Vec3 delta = p[l].pos_b - p[l].pos_a;
      if (delta.norm() < kCoincidentDistance) {
        ++coincident;
        EXPECT_EQ(scalar.normal, Vec3::UnitY());
        EXPECT_EQ(scalar.distance, kCoincidentDistance);
      } else {
        // The normal is Eigen's delta / delta.norm().
        check.same("normal as Eigen's", l, scalar.normal, delta / delta.norm(), item);
      }
      if (scalar.disk_radius2 <= 0) {
        ++apart;
        EXPECT_EQ(bits(scalar.disk_area), bits(0.0));
      } else {
        ++touching;
      }
      a_larger += p[l].r_a > p[l].r_b;
      b_larger += p[l].r_a < p[l].r_b;
      equal += p[l].r_a == p[l].r_b;
    }
  }
  EXPECT_EQ(check.failures, 0);
  EXPECT_GT(check.checks, 8000 * 8);
  for (int n : {a_larger, b_larger, equal, coincident, apart, touching}) EXPECT_GT(n, 500);
}

// ---- c. contact_kernel<DoublePair> against contact_kernel<double> -----------------------------

// The defaults of WorldParams, as contact_forces.cpp takes them.
ContactConstants default_constants(double collision_damping) {
  const WorldParams params;
  const auto& mech = params.mechanics;
  const auto& adh = params.adhesion;
  return {mech.collision_factor, collision_damping, adh.min_anchor_depth, adh.bond_reach,
          adh.max_bond_length,   adh.bond_strength, adh.damping_ratio,    params.simulation.dt};
}

// A plausible contact: overlapping cells of radii 8-14 (a few just apart), pressures of both
// signs, anchors either anywhere or near the line of centres (as init_anchors places them, then
// moved a little), so that anchors slide onto the plane and bonds both stretch beyond the
// maximum length and stay within it.
ContactInput<double> random_contact(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto in_range = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  ContactInput<double> in;
  in.radius_a = in_range(8.0, 14.0);
  in.radius_b = unit(rng) < 0.15 ? in.radius_a : in_range(8.0, 14.0);
  const double sum = in.radius_a + in.radius_b;
  const double d = unit(rng) < 0.05 ? sum * in_range(1.0, 1.2) : sum * in_range(0.55, 0.98);
  const Vec3 normal = random_unit(rng);
  const Vec3 pos_a = random_vec(rng, 300.0), pos_b = pos_a + d * normal;
  const auto to_lanes = [](const Vec3& v) { return Vec3Of<double>{v.x(), v.y(), v.z()}; };
  const auto quat_to_lanes = [&](const Quat& q) {
    return QuatOf<double>{q.w(), to_lanes(q.vec())};
  };
  in.position_a = to_lanes(pos_a);
  in.position_b = to_lanes(pos_b);
  in.mass_a = in_range(0.5, 200.0);
  in.mass_b = in_range(0.5, 200.0);
  in.pressure_a = in_range(-1.0, 1.0);
  in.pressure_b = in_range(-1.0, 1.0);
  in.relative_velocity = to_lanes(random_vec(rng, 3.0));
  const Quat q_a = random_rotation(rng), q_b = random_rotation(rng);
  in.orientation_a = quat_to_lanes(q_a);
  in.orientation_b = quat_to_lanes(q_b);
  in.alpha = unit(rng) < 0.5 ? 0.0 : 1.0;
  const double spread = unit(rng) < 0.3 ? -1.0 : in_range(0.0, 0.6);
  const auto anchor = [&](const Quat& q, const Vec3& toward) {
    const Vec3 world =
        spread < 0 ? random_unit(rng) : (toward + spread * random_unit(rng)).normalized();
    return to_lanes((q.conjugate() * world).normalized());
  };
  in.anchor_dir_a = anchor(q_a, normal);
  in.anchor_dir_b = anchor(q_b, -normal);
  in.anchor_depth_a = in_range(5.0, 14.0);
  in.anchor_depth_b = in_range(5.0, 14.0);
  in.elongation = in_range(0.0, 6.0);
  return in;
}

// Lane l of the pair is in[l].
ContactInput<DoublePair> pair_of(const ContactInput<double> (&in)[2]) {
  const auto pd = [&](double ContactInput<double>::*m) { return DoublePair(in[0].*m, in[1].*m); };
  const auto pv = [&](Vec3Of<double> ContactInput<double>::*m) {
    const Vec3Of<double>&u = in[0].*m, &v = in[1].*m;
    return Vec3Of<DoublePair>{{u.x, v.x}, {u.y, v.y}, {u.z, v.z}};
  };
  const auto pq = [&](QuatOf<double> ContactInput<double>::*m) {
    const QuatOf<double>&u = in[0].*m, &v = in[1].*m;
    return QuatOf<DoublePair>{{u.w, v.w},
                              {{u.vec.x, v.vec.x}, {u.vec.y, v.vec.y}, {u.vec.z, v.vec.z}}};
  };
  using I = ContactInput<double>;
  ContactInput<DoublePair> p;
  p.position_a = pv(&I::position_a);
  p.position_b = pv(&I::position_b);
  p.radius_a = pd(&I::radius_a);
  p.radius_b = pd(&I::radius_b);
  p.mass_a = pd(&I::mass_a);
  p.mass_b = pd(&I::mass_b);
  p.pressure_a = pd(&I::pressure_a);
  p.pressure_b = pd(&I::pressure_b);
  p.relative_velocity = pv(&I::relative_velocity);
  p.orientation_a = pq(&I::orientation_a);
  p.orientation_b = pq(&I::orientation_b);
  p.alpha = pd(&I::alpha);
  p.anchor_dir_a = pv(&I::anchor_dir_a);
  p.anchor_dir_b = pv(&I::anchor_dir_b);
  p.anchor_depth_a = pd(&I::anchor_depth_a);
  p.anchor_depth_b = pd(&I::anchor_depth_b);
  p.elongation = pd(&I::elongation);
  return p;
}

// Every output of lane l of `pair` against the scalar output.
void compare_outputs(const ContactOutput<DoublePair>& pair, int l,
                     const ContactOutput<double>& scalar, int item, BitChecker& check) {
  const auto same = [&](const char* what, const DoublePair& p, double s) {
    check.same(what, l, lane(p, l), s, item);
  };
  const auto same_vec = [&](const char* what, const Vec3Of<DoublePair>& p,
                            const Vec3Of<double>& s) {
    check.same(what, l, lane_vec(p, l), lane_vec(s, 0), item);
  };
  same_vec("geometry.normal", pair.geometry.normal, scalar.geometry.normal);
  same("geometry.distance", pair.geometry.distance, scalar.geometry.distance);
  same("geometry.plane_a", pair.geometry.plane_a, scalar.geometry.plane_a);
  same("geometry.plane_b", pair.geometry.plane_b, scalar.geometry.plane_b);
  same("geometry.disk_radius2", pair.geometry.disk_radius2, scalar.geometry.disk_radius2);
  same("geometry.disk_area", pair.geometry.disk_area, scalar.geometry.disk_area);
  same("cap_volume_a", pair.cap_volume_a, scalar.cap_volume_a);
  same("cap_volume_b", pair.cap_volume_b, scalar.cap_volume_b);
  same_vec("push", pair.push, scalar.push);
  same_vec("bond", pair.bond, scalar.bond);
  same_vec("torque_a", pair.torque_a, scalar.torque_a);
  same_vec("torque_b", pair.torque_b, scalar.torque_b);
  same_vec("anchor_dir_a", pair.anchor_dir_a, scalar.anchor_dir_a);
  same_vec("anchor_dir_b", pair.anchor_dir_b, scalar.anchor_dir_b);
  same("anchor_depth_a", pair.anchor_depth_a, scalar.anchor_depth_a);
  same("anchor_depth_b", pair.anchor_depth_b, scalar.anchor_depth_b);
  same("elongation", pair.elongation, scalar.elongation);
  same("adhesion_area", pair.adhesion_area, scalar.adhesion_area);
}

// Which branches of the kernel a contact takes, recomputed with the kernel's scalar pieces.
struct Branches {
  bool bond_slides;   // the bond is longer than max_bond_length: both anchors slide
  bool anchor_slide;  // an anchor moved inward onto the contact plane
  bool apart;         // disk_radius2 <= 0 (the caller drops the contact)
};

Branches branches_of(const ContactInput<double>& in, const ContactOutput<double>& out,
                     const ContactConstants& k) {
  const ContactGeometryOf<double>& g = out.geometry;
  const Vec3Of<double> dir_a = rotate(in.orientation_a, in.anchor_dir_a);
  const Vec3Of<double> dir_b = rotate(in.orientation_b, in.anchor_dir_b);
  const double depth_a = slid_anchor_depth(dir_a, g.normal, g.plane_a, in.anchor_depth_a, k);
  const double depth_b = slid_anchor_depth(dir_b, -g.normal, g.plane_b, in.anchor_depth_b, k);
  const Vec3Of<double> span = (in.position_b + dir_b * depth_b) - (in.position_a + dir_a * depth_a);
  return {norm(span) > k.max_bond_length,
          depth_a < in.anchor_depth_a || depth_b < in.anchor_depth_b, g.disk_radius2 <= 0};
}

template <bool kDamped>
void check_kernel_lanes(const ContactConstants& k) {
  std::mt19937_64 rng(kDamped ? 1234 : 4321);
  BitChecker check;
  int slides = 0, stays = 0, anchor_slides = 0, apart = 0, mixed_slides = 0, adhering = 0;
  constexpr int kPairs = 3000;
  for (int item = 0; item < kPairs; ++item) {
    const ContactInput<double> in[2] = {random_contact(rng), random_contact(rng)};
    const ContactOutput<DoublePair> pair = contact_kernel<DoublePair, kDamped>(pair_of(in), k);
    bool lane_slides[2];
    for (int l = 0; l < 2; ++l) {
      const ContactOutput<double> scalar = contact_kernel<double, kDamped>(in[l], k);
      compare_outputs(pair, l, scalar, item, check);
      const Branches b = branches_of(in[l], scalar, k);
      lane_slides[l] = b.bond_slides;
      (b.bond_slides ? slides : stays) += 1;
      anchor_slides += b.anchor_slide;
      apart += b.apart;
      adhering += in[l].alpha > 0 && !b.apart;
      if (b.bond_slides) {
        EXPECT_EQ(scalar.elongation, k.max_bond_length);
      }
    }
    mixed_slides += lane_slides[0] != lane_slides[1];
  }
  EXPECT_EQ(check.failures, 0);
  EXPECT_EQ(check.checks, 2 * kPairs * 32);  // 32 numbers per contact
  // Every branch occurred, also with the two lanes of a pair on different sides.
  EXPECT_GT(slides, 200);
  EXPECT_GT(stays, 200);
  EXPECT_GT(anchor_slides, 200);
  EXPECT_GT(mixed_slides, 200);
  EXPECT_GT(apart, 20);
  EXPECT_GT(adhering, 200);
  std::printf(
      "kDamped = %d: %d sliding bonds, %d within max length, %d anchor slides, %d pairs "
      "with one lane sliding, %d apart, %d adhering\n",
      kDamped, slides, stays, anchor_slides, mixed_slides, apart, adhering);
}

TEST(ContactKernel, EachLaneOfDoublePairGivesTheScalarBitsUndamped) {
  check_kernel_lanes<false>(default_constants(0.0));
}

TEST(ContactKernel, EachLaneOfDoublePairGivesTheScalarBitsDamped) {
  check_kernel_lanes<true>(default_constants(0.7));
}

// ---- d. collision damping --------------------------------------------------------------------

// Two overlapping cells without adhesion; v_b - v_a is `relative_velocity`.
ContactInput<double> colliding_pair(const Vec3& normal, const Vec3& relative_velocity,
                                    double pressure_a, double pressure_b) {
  const auto to_lanes = [](const Vec3& v) { return Vec3Of<double>{v.x(), v.y(), v.z()}; };
  const Vec3 pos_a(12.0, -3.0, 40.0), pos_b = pos_a + 19.0 * normal;
  ContactInput<double> in;
  in.position_a = to_lanes(pos_a);
  in.position_b = to_lanes(pos_b);
  in.radius_a = 10.0;
  in.radius_b = 12.0;
  in.mass_a = in.mass_b = 30.0;
  in.pressure_a = pressure_a;
  in.pressure_b = pressure_b;
  in.relative_velocity = to_lanes(relative_velocity);
  in.orientation_a = in.orientation_b = {1.0, {0.0, 0.0, 0.0}};
  in.alpha = 0.0;
  in.anchor_dir_a = to_lanes(normal);
  in.anchor_dir_b = to_lanes(-normal);
  in.anchor_depth_a = in.anchor_depth_b = 9.0;
  in.elongation = 0.0;
  return in;
}

TEST(ContactKernel, CollisionDampingAddsDampingTimesApproachSpeedAlongTheNormal) {
  const double damping = 0.7;
  const ContactConstants k = default_constants(damping);
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 normal = random_unit(rng);
    const double s = 0.05 + 5.0 * trial / 50.0;
    // Positive, mixed and negative pressures: without pressure the damping alone pushes.
    const double pressures[][2] = {{0.3, 0.2}, {0.4, -0.3}, {-0.2, -0.1}};
    for (const auto& p : pressures) {
      const auto push_along = [&](const Vec3& rel, bool damped, Vec3& push) {
        const ContactInput<double> in = colliding_pair(normal, rel, p[0], p[1]);
        const ContactOutput<double> out =
            damped ? contact_kernel<double, true>(in, k) : contact_kernel<double, false>(in, k);
        push = lane_vec(out.push, 0);
        // The contact normal points from a to b.
        EXPECT_LT((lane_vec(out.geometry.normal, 0) - normal).norm(), 1e-14);
        return push.dot(normal);
      };
      Vec3 undamped, approaching, separating, sliding;
      const double base = push_along(-s * normal, false, undamped);
      const double in_push = push_along(-s * normal, true, approaching);
      const double out_push = push_along(s * normal, true, separating);
      const Vec3 tangent = normal.cross(random_unit(rng)).normalized();
      const double side_push = push_along(s * tangent, true, sliding);
      const double tolerance = 1e-12 * (std::abs(base) + damping * s);
      EXPECT_GE(base, 0.0);
      EXPECT_NEAR(in_push - base, damping * s, tolerance) << "s = " << s;
      EXPECT_NEAR(base - out_push, damping * s, tolerance) << "s = " << s;
      EXPECT_GT(in_push, base);
      EXPECT_LT(out_push, base);
      // Tangential motion is not damped by the collision term.
      EXPECT_NEAR(side_push, base, tolerance) << "s = " << s;
      // The pushes lie along the contact normal.
      for (const Vec3& push : {undamped, approaching, separating, sliding})
        EXPECT_LE(push.cross(normal).norm(), 1e-12 * (push.norm() + 1e-300));
      // Approaching cells are pushed apart (b along +normal).
      EXPECT_GT(in_push, 0.0);
    }
  }
}

}  // namespace
}  // namespace benthic
