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

  // The contacts of each cell: contacts[0, covered) are listed in `adjacency`, the later ones
  // (appended since it was built) are not.
  struct CellContacts {
    const ContactAdjacency& adjacency;
    std::size_t covered;
  };
  // The contacts of each of `cells` cells: the last contact search's adjacency while it still
  // describes them and `contacts`, else one built here over all of them. Valid while neither
  // changes.
  CellContacts contacts_of_cells(const std::vector<Contact>& contacts, std::size_t cells);

  // Only the search for new contacts (e.g. after cells were placed by hand).
  void find_new_contacts(const WorldParams& params, const CellStore& cells,
                         std::vector<Contact>& contacts) {
    search_.find_new_contacts(cells, contacts, params);
  }

 private:
  ContactSearch search_;      // reusable scratch: the grid and adjacency
  ContactAdjacency rebuilt_;  // when the search's adjacency no longer matches
};

// Inline: a step calls it once, and a call was measured to cost about 0.5 % of a one-cell
// organism's step.
inline Physics::CellContacts Physics::contacts_of_cells(const std::vector<Contact>& contacts,
                                                        std::size_t cells) {
  const ContactAdjacency& found = search_.adjacency();
  const std::size_t covered = search_.adjacency_contacts();
  if (found.offset.size() == cells + 1 && covered <= contacts.size() &&
      found.contact.size() == 2 * covered)
    return {found, covered};
  rebuilt_.rebuild(contacts, cells);
  return {rebuilt_, contacts.size()};
}

// Throws NumericalError naming the first cell whose state is not finite.
void check_finite(const CellStore& cells);

}  // namespace benthic
