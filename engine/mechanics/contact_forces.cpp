#include "engine/mechanics/contact_forces.hpp"

#include <algorithm>

#include "engine/core/cpu_dispatch.hpp"
#include "engine/mechanics/contact_geometry.hpp"
#include "engine/mechanics/contact_kernel.hpp"

namespace benthic {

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

static_assert(sizeof(Contact) == 160, "process_contacts writes every field: add the new one there");

// Contacts first .. first + lanes - 1 through the kernel, then applied one after the other in
// contact order (kept: how many contacts survive before `first`; survivors move down to it).
// Every field of a Contact is written here, so that a survivor needs no copy.
// Flattened: GCC otherwise leaves the gathers as calls, and the lanes pass through memory.
template <class T, bool kDamped>
[[gnu::flatten]] BENTHIC_CPU_DISPATCH void process_contacts(
    CellStore& cells, std::vector<Contact>& contacts, std::size_t first,
    const ContactConstants& constants, double real_threshold, std::size_t& kept) {
  constexpr int kLanes = Lanes<T>::count;
  const Contact* c[kLanes];
  double alpha[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    c[l] = &contacts[first + l];
    const bool was_real = c[l]->alpha > real_threshold;
    alpha[l] = adhesion_coefficient(cells.solid[c[l]->a], cells.solid[c[l]->b], was_real);
  }
  const auto gather = [&](auto&& value_of) {
    return Lanes<T>::gather([&](int l) { return value_of(*c[l]); });
  };
  const auto cell_vec = [&](const std::vector<Vec3>& of_cell, bool of_a) {
    return gather_vec<T>([&](int l) -> const Vec3& { return of_cell[of_a ? c[l]->a : c[l]->b]; });
  };
  const auto cell_quat = [&](bool of_a) {
    return gather_quat<T>(
        [&](int l) -> const Quat& { return cells.orientation[of_a ? c[l]->a : c[l]->b]; });
  };
  const auto contact_vec = [&](Vec3 Contact::*member) {
    return gather_vec<T>([&](int l) -> const Vec3& { return c[l]->*member; });
  };
  ContactInput<T> in;
  in.position_a = cell_vec(cells.position, true);
  in.position_b = cell_vec(cells.position, false);
  in.radius_a = gather([&](const Contact& ct) { return cells.radius[ct.a]; });
  in.radius_b = gather([&](const Contact& ct) { return cells.radius[ct.b]; });
  in.mass_a = gather([&](const Contact& ct) { return cells.mass[ct.a]; });
  in.mass_b = gather([&](const Contact& ct) { return cells.mass[ct.b]; });
  in.pressure_a = gather([&](const Contact& ct) { return cells.pressure[ct.a]; });
  in.pressure_b = gather([&](const Contact& ct) { return cells.pressure[ct.b]; });
  if constexpr (kDamped)
    in.relative_velocity = gather_vec<T>(
        [&](int l) -> Vec3 { return cells.velocity[c[l]->b] - cells.velocity[c[l]->a]; });
  in.orientation_a = cell_quat(true);
  in.orientation_b = cell_quat(false);
  in.alpha = Lanes<T>::gather([&](int l) { return alpha[l]; });
  in.anchor_dir_a = contact_vec(&Contact::anchor_dir_a);
  in.anchor_dir_b = contact_vec(&Contact::anchor_dir_b);
  in.anchor_depth_a = gather([](const Contact& ct) { return ct.anchor_depth_a; });
  in.anchor_depth_b = gather([](const Contact& ct) { return ct.anchor_depth_b; });
  in.elongation = gather([](const Contact& ct) { return ct.elongation; });

  const ContactOutput<T> out = contact_kernel<T, kDamped>(in, constants);

  for (int l = 0; l < kLanes; ++l) {
    // The cells came apart: the contact (and bond) ends.
    if (lane(out.geometry.disk_radius2, l) <= 0) continue;
    const std::uint32_t a = contacts[first + l].a, b = contacts[first + l].b;
    // A survivor is written straight to its place among the kept (at or before its own; every
    // field is rewritten, and no contact still to be read lies there).
    Contact& ct = contacts[kept++];
    ct.a = a;
    ct.b = b;
    store_geometry(out.geometry, l, ct);
    // V and the free areas over the kept contacts, in contact order.
    cells.volume[a] -= lane(out.cap_volume_a, l);
    cells.volume[b] -= lane(out.cap_volume_b, l);
    cells.free_area[a] -= ct.disk_area;
    cells.free_area[b] -= ct.disk_area;
    ct.alpha = alpha[l];
    const Vec3 push = lane_vec(out.push, l);
    cells.force[a] -= push;
    cells.force[b] += push;
    ct.anchor_dir_a = lane_vec(out.anchor_dir_a, l);
    ct.anchor_dir_b = lane_vec(out.anchor_dir_b, l);
    ct.anchor_depth_a = lane(out.anchor_depth_a, l);
    ct.anchor_depth_b = lane(out.anchor_depth_b, l);
    ct.adhesion_area = lane(out.adhesion_area, l);
    ct.elongation = lane(out.elongation, l);
    if (ct.alpha > 0) {
      const Vec3 bond = lane_vec(out.bond, l);
      cells.force[a] += bond;
      cells.force[b] -= bond;
      cells.torque[a] += lane_vec(out.torque_a, l);
      cells.torque[b] -= lane_vec(out.torque_b, l);
    }
  }
}

// The contact loop: contacts go through the kernel two at a time (DoublePair), the last odd one
// alone.
template <bool kDamped>
void contact_forces(CellStore& cells, std::vector<Contact>& contacts, const WorldParams& params) {
  const auto& mech = params.mechanics;
  const auto& adh = params.adhesion;
  const ContactConstants constants{
      mech.collision_factor, mech.collision_damping, adh.min_anchor_depth, adh.bond_reach,
      adh.max_bond_length,   adh.bond_strength,      adh.damping_ratio,    params.simulation.dt};
  const std::size_t n = cells.size();
  for (std::size_t i = 0; i < n; ++i) {
    cells.volume[i] = sphere_volume(cells.radius[i]);
    cells.free_area[i] = cells.area[i];
  }
  const std::size_t count = contacts.size();
  std::size_t kept = 0, k = 0;
  for (; k + 2 <= count; k += 2)
    process_contacts<DoublePair, kDamped>(cells, contacts, k, constants, adh.real_threshold, kept);
  if (k < count)
    process_contacts<double, kDamped>(cells, contacts, k, constants, adh.real_threshold, kept);
  contacts.resize(kept);
  const double min_v = params.mechanics.min_volume_fraction;
  for (std::size_t i = 0; i < n; ++i) {
    cells.volume[i] = std::max(cells.volume[i], min_v * sphere_volume(cells.rest_radius[i]));
    cells.free_area[i] = std::max(cells.free_area[i], 0.0);
  }
}

}  // namespace

void apply_contact_forces_and_measure(CellStore& cells, std::vector<Contact>& contacts,
                                      const WorldParams& params) {
  if (params.mechanics.collision_damping > 0)
    contact_forces<true>(cells, contacts, params);
  else
    contact_forces<false>(cells, contacts, params);
}

}  // namespace benthic
