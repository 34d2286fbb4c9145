#include "engine/mechanics/contact_search.hpp"

#include <algorithm>

#include "engine/mechanics/contact_forces.hpp"
#include "engine/mechanics/contact_geometry.hpp"

namespace benthic {

double membrane_distance(std::size_t cell, const Vec3& u, const CellStore& cells,
                         const std::vector<Contact>& contacts, const ContactAdjacency& adjacency) {
  double distance = cells.radius[cell];
  for (std::uint32_t p = adjacency.begin(cell); p < adjacency.end(cell); ++p) {
    const Contact& c = contacts[adjacency.contact[p]];
    const bool is_a = c.a == cell;
    const double cosine = (is_a ? c.normal : Vec3(-c.normal)).dot(u);
    if (cosine > 0) distance = std::min(distance, (is_a ? c.plane_a : c.plane_b) / cosine);
  }
  return distance;
}

void ContactSearch::find_new_contacts(const CellStore& cells, std::vector<Contact>& contacts,
                                      const WorldParams& params) {
  const std::size_t n = cells.size();
  if (n < 2) return;
  const double max_radius = *std::max_element(cells.radius.begin(), cells.radius.end());
  grid_.rebuild(cells.position, 2.0 * max_radius);
  adjacency_.rebuild(contacts, n);
  const double tolerance = params.mechanics.contact_tolerance;
  found_.clear();
  grid_.for_each_nearby_pair([&](std::uint32_t i, std::uint32_t j) {
    const Vec3 delta = cells.position[j] - cells.position[i];
    const double reach = cells.radius[i] + cells.radius[j];
    const double d2 = delta.squaredNorm();
    if (d2 >= reach * reach) return;
    for (std::uint32_t p = adjacency_.begin(i); p < adjacency_.end(i); ++p) {
      const Contact& c = contacts[adjacency_.contact[p]];
      if (c.a == j || c.b == j) return;  // already in contact
    }
    const double d = std::sqrt(d2);
    const Vec3 u = d > kCoincidentDistance ? Vec3(delta / d) : Vec3::UnitY();
    const double membranes = membrane_distance(i, u, cells, contacts, adjacency_) +
                             membrane_distance(j, -u, cells, contacts, adjacency_);
    if (d < tolerance * membranes) found_.emplace_back(i, j);
  });
  // Creation order must not depend on the grid's traversal.
  std::sort(found_.begin(), found_.end());
  for (const auto& [i, j] : found_) {
    Contact c;
    c.a = i;
    c.b = j;
    update_contact_geometry(c, cells.position[i], cells.position[j], cells.radius[i],
                            cells.radius[j]);
    init_anchors(c, cells);
    contacts.push_back(c);
  }
}

}  // namespace benthic
