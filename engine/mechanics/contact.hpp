// Persistent contacts between cells (SPEC.md §3.2, §3.3), in a flat array in creation order.
// A contact outlives neighbour-search rebuilds, so that its adhesion anchors persist until its
// disk area reaches 0.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/vec.hpp"

namespace benthic {

struct Contact {
  std::uint32_t a = 0, b = 0;  // cell indices, a < b (creation order)
  // Geometry of the last contact update.
  Vec3 normal = Vec3::UnitX();  // unit vector from a's centre toward b's
  double distance = 0;          // between centres
  double plane_a = 0;           // distance from a's centre to the contact plane
  double plane_b = 0;           // distance from b's centre to the contact plane
  double disk_radius2 = 0;      // rho^2 of the contact disk
  double disk_area = 0;         // A_c = pi rho^2
  // Adhesion.
  double alpha = 0;                    // adhesion coefficient of the last update (SPEC 5.4)
  double adhesion_area = 0;            // A_adh of the last update
  Vec3 anchor_dir_a = Vec3::UnitX();   // anchor direction in a's local frame
  Vec3 anchor_dir_b = -Vec3::UnitX();  // anchor direction in b's local frame
  double anchor_depth_a = 0;
  double anchor_depth_b = 0;
  double elongation = 0;  // |o_b - o_a| of the last update (0 before the first: de/dt = e/dt)
};

// Per-cell lists of contact indices (compressed sparse rows), rebuilt from the contact array.
struct ContactAdjacency {
  std::vector<std::uint32_t> offset;        // size cells + 1
  std::vector<std::uint32_t> contact;       // contact indices, per cell in contact order
  std::vector<std::uint32_t> partner;       // the other cell of contact[p], for quick lookups
  std::vector<std::uint32_t> fill_scratch;  // rebuild's, kept so that a step allocates nothing

  // The lists of `contacts` among `cell_count` cells; kept as they are when the cells' count and
  // every contact's pair are those of the last build (most steps of a small organism).
  void rebuild(const std::vector<Contact>& contacts, std::size_t cell_count);
  // Contacts of cell i: contact[offset[i]] .. contact[offset[i + 1] - 1].
  std::uint32_t begin(std::size_t i) const { return offset[i]; }
  std::uint32_t end(std::size_t i) const { return offset[i + 1]; }

 private:
  bool built_from(const std::vector<Contact>& contacts, std::size_t cell_count) const;

  std::size_t built_cells_ = SIZE_MAX;      // cell_count of the last build (none yet)
  std::vector<std::uint64_t> built_pairs_;  // (a << 32) | b of every contact of the last build
};

// Removes the contacts of dead cells and renumbers the others' cell indices after the cells were
// compacted with the same keep mask.
void remap_contacts(std::vector<Contact>& contacts, const std::vector<std::uint8_t>& keep_cell);

}  // namespace benthic
