// The search for new contacts after integration (SPEC.md §3.2, phase 6e of the step).
#pragma once

#include <algorithm>
#include <span>
#include <utility>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/mechanics/uniform_grid.hpp"

namespace benthic {

// One of a cell's contact planes as the cell sees it: the unit normal toward the partner and the
// plane's distance from the cell's centre.
struct MembranePlane {
  Vec3 normal;
  double distance;
};

// The plane of contact c as its cell `cell` (c.a or c.b) sees it.
inline MembranePlane membrane_plane(const Contact& c, std::size_t cell) {
  return c.a == cell ? MembranePlane{c.normal, c.plane_a} : MembranePlane{-c.normal, c.plane_b};
}

// The distance from a cell's centre to its membrane along the unit vector u: its radius R_d, cut
// short by its contact planes.
inline double membrane_distance(double radius, std::span<const MembranePlane> planes,
                                const Vec3& u) {
  double distance = radius;
  for (const MembranePlane& plane : planes) {
    const double cosine = plane.normal.dot(u);
    if (cosine > 0) distance = std::min(distance, plane.distance / cosine);
  }
  return distance;
}

// The same for cell `cell` with the planes of its contacts in `adjacency`.
double membrane_distance(std::size_t cell, const Vec3& u, const CellStore& cells,
                         const std::vector<Contact>& contacts, const ContactAdjacency& adjacency);

// New contacts are looked for among candidate pairs (a Verlet list). Each cell keeps a reference:
// the position P and radius rho it had when its candidates were last found; every pair outside
// the list has |P_a - P_b| >= rho_a + rho_b + skin. A pair can only have come within contact
// distance R_a + R_b if its cells' drifts (distance moved since the reference, plus growth
// beyond rho: shrinking brings no one nearer) add up to more than skin. So a cell whose drift
// exceeds skin / 2 ("stale", daughters included) gets its candidates found again, against every
// cell, with a margin that keeps the invariant for the other cell's older reference (its
// movement, plus its shrinkage below rho). Then the search is exact. A full rebuild on the grid
// happens when many cells are stale at once, or when the cells changed without `remove_cells`
// being told.
class ContactSearch {
 public:
  // Appends, in (a, b) order, a contact for every pair of cells that is not yet in contact, whose
  // centres are closer than R_a + R_b and closer than tolerance x the sum of their membrane
  // distances along the line of centres.
  void find_new_contacts(const CellStore& cells, std::vector<Contact>& contacts,
                         const WorldParams& params);

  // The cells were compacted with `keep` (one flag per cell, daughters born since the last
  // search included): the candidate pairs and references follow the survivors, so that deaths
  // do not force a rebuild.
  void remove_cells(const std::vector<std::uint8_t>& keep);

  // The contacts of every cell as the last find_new_contacts found them, before it appended its
  // new contacts: contacts[0, adjacency_contacts()) are in it, the new ones follow in the array.
  // Valid while neither the contacts nor the cells change.
  const ContactAdjacency& adjacency() const { return adjacency_; }
  std::size_t adjacency_contacts() const { return adjacency_contacts_; }

  // How many times the candidate list was rebuilt from the grid (for benchmarks).
  std::size_t rebuilds() const { return rebuilds_; }

 private:
  static constexpr double kSkin =
      12.0;  // world units; a speed knob only, results do not depend on it
  // Buckets per reach of the stale cells' grid: a speed knob only, as kSkin.
  static constexpr double kBucketsPerReach = 2.0;

  // Distance cell i moved since its reference.
  double movement(const CellStore& cells, std::size_t i) const;
  void rebuild_candidates(const CellStore& cells);
  void refresh_stale_cells(const CellStore& cells);
  // The rows with the stale cells' pairs dropped and the pairs of added_ (lower, higher) put
  // in, for n cells (the cells beyond the old rows have only added pairs).
  void merge_rows(std::size_t n);
  // The contact planes of cell i, gathered from the contacts on first use in a search.
  std::span<const MembranePlane> planes_of(std::uint32_t i, const std::vector<Contact>& contacts);

  UniformGrid grid_;
  ContactAdjacency adjacency_;
  // The candidate pairs, kept as rows from search to search (only the stale cells' change):
  // the higher cells of cell i's pairs are row_partner_[row_offset_[i], row_offset_[i + 1]).
  std::vector<std::uint32_t> row_offset_{0}, row_partner_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> added_;  // pairs found by this search
  std::vector<std::uint32_t> added_offset_, added_partner_, row_fill_, next_offset_, next_partner_;
  std::vector<CellId> reference_id_;
  std::vector<Vec3> reference_position_;
  std::vector<double> reference_radius_;
  std::vector<std::uint8_t> stale_;
  // Per up-to-date cell: its movement plus its shrinkage below its reference radius, which
  // a stale partner's margin must cover.
  std::vector<double> slack_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> found_;
  std::vector<std::uint32_t> partner_mark_;    // partner_mark_[j] == i: j is in contact with i
  std::vector<MembranePlane> planes_;          // per adjacency entry, valid where gathered
  std::vector<std::uint8_t> planes_gathered_;  // per cell
  std::vector<std::uint32_t> new_index_;
  std::size_t adjacency_contacts_ = 0;  // contacts in adjacency_
  std::size_t rebuilds_ = 0;
};

}  // namespace benthic
