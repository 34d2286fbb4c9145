// The search for new contacts after integration (SPEC.md §3.2, phase 6e of the step).
#pragma once

#include <utility>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/mechanics/uniform_grid.hpp"

namespace benthic {

// The distance from a cell's centre to its membrane along the unit vector u: R_d, cut short by
// the cell's existing contact planes.
double membrane_distance(std::size_t cell, const Vec3& u, const CellStore& cells,
                         const std::vector<Contact>& contacts, const ContactAdjacency& adjacency);

class ContactSearch {
 public:
  // Appends, in (a, b) order, a contact for every pair of cells that is not yet in contact, whose
  // centres are closer than R_a + R_b and closer than tolerance x the sum of their membrane
  // distances along the line of centres.
  void find_new_contacts(const CellStore& cells, std::vector<Contact>& contacts,
                         const WorldParams& params);

 private:
  UniformGrid grid_;
  ContactAdjacency adjacency_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> found_;
};

}  // namespace benthic
