// Small helpers to build mechanical scenes for the engine's tests.
#pragma once

#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/mechanics/physics.hpp"

namespace benthic::test {

struct Scene {
  WorldParams params = world_params(Preset::paper);
  CellStore cells;
  std::vector<Contact> contacts;
  Physics physics;

  std::size_t add(const Vec3& at, double relative_volume = 1.0) {
    return cells.add(CellId{static_cast<std::uint32_t>(cells.size())}, at, relative_volume, params);
  }
  // Finds the initial contacts of cells placed by hand, as the world does after a division.
  void settle_contacts() { physics.find_new_contacts(params, cells, contacts); }
  void step(int n = 1) {
    for (int i = 0; i < n; ++i) physics.step(params, cells, contacts);
  }
  double distance(std::size_t i, std::size_t j) const {
    return (cells.position[i] - cells.position[j]).norm();
  }
  Vec3 momentum() const {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < cells.size(); ++i) p += cells.mass[i] * cells.velocity[i];
    return p;
  }
};

// A world with no buoyancy: cells in the water only feel contacts and drag.
inline Scene weightless_water_scene() {
  Scene s;
  s.params.environment.buoyancy = 0;
  return s;
}

}  // namespace benthic::test
