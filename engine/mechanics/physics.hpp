// One physics step of the cell world (SPEC.md §5.1, phase 6): volumes, forces, contacts,
// dynamic radii, integration, and the search for new contacts.
#pragma once

#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/mechanics/contact_search.hpp"

namespace benthic {

class Physics {
 public:
  // Advances the cells by one time step. Throws NumericalError when a position, velocity or
  // radius stops being finite.
  void step(const WorldParams& params, CellStore& cells, std::vector<Contact>& contacts);

  // The cells were compacted with `keep` (see ContactSearch::remove_cells).
  void remove_cells(const std::vector<std::uint8_t>& keep) { search_.remove_cells(keep); }

  // The contacts of every cell in the last contact search, before its new contacts were
  // appended (ContactSearch::adjacency); the contacts from adjacency_contacts() on are not in it.
  const ContactAdjacency& adjacency() const { return search_.adjacency(); }
  std::size_t adjacency_contacts() const { return search_.adjacency_contacts(); }

  // Only the search for new contacts (e.g. after cells were placed by hand).
  void find_new_contacts(const WorldParams& params, const CellStore& cells,
                         std::vector<Contact>& contacts) {
    search_.find_new_contacts(cells, contacts, params);
  }

 private:
  ContactSearch search_;  // reusable scratch: the grid and adjacency
};

// Throws NumericalError naming the first cell whose state is not finite.
void check_finite(const CellStore& cells);

}  // namespace benthic
