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

// New contacts are looked for among candidate pairs (a Verlet list): the pairs closer than
// R_a + R_b + skin when the list was built. The list is rebuilt with the grid whenever some cell
// has moved or grown by more than skin / 2 since, which keeps the search exact: a pair outside
// the list cannot have come within contact distance. Daughters appended since the last build
// get their candidates by a scan over every cell, with a margin that covers the older cells'
// drift; any removal of cells rebuilds the list.
class ContactSearch {
 public:
  // Appends, in (a, b) order, a contact for every pair of cells that is not yet in contact, whose
  // centres are closer than R_a + R_b and closer than tolerance x the sum of their membrane
  // distances along the line of centres.
  void find_new_contacts(const CellStore& cells, std::vector<Contact>& contacts,
                         const WorldParams& params);

  // How many times the candidate list was rebuilt from the grid (for benchmarks).
  std::size_t rebuilds() const { return rebuilds_; }

 private:
  static constexpr double kSkin =
      8.0;  // world units; a speed knob only, results do not depend on it

  // Movement plus growth of cell i since the list was built.
  double drift(const CellStore& cells, std::size_t i) const;
  void rebuild_candidates(const CellStore& cells);
  void add_candidates_of_new_cells(const CellStore& cells);

  UniformGrid grid_;
  ContactAdjacency adjacency_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> candidates_;
  std::vector<CellId> reference_id_;
  std::vector<Vec3> reference_position_;
  std::vector<double> reference_radius_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> found_;
  std::size_t rebuilds_ = 0;
};

}  // namespace benthic
