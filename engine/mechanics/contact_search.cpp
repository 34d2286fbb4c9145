#include "engine/mechanics/contact_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/core/compact.hpp"
#include "engine/mechanics/contact_forces.hpp"
#include "engine/mechanics/contact_geometry.hpp"

namespace benthic {

double membrane_distance(std::size_t cell, const Vec3& u, const CellStore& cells,
                         const std::vector<Contact>& contacts, const ContactAdjacency& adjacency) {
  std::vector<MembranePlane> planes;
  for (std::uint32_t p = adjacency.begin(cell); p < adjacency.end(cell); ++p)
    planes.push_back(membrane_plane(contacts[adjacency.contact[p]], cell));
  return membrane_distance(cells.radius[cell], planes, u);
}

std::span<const MembranePlane> ContactSearch::planes_of(std::uint32_t i,
                                                        const std::vector<Contact>& contacts) {
  const std::uint32_t first = adjacency_.begin(i), last = adjacency_.end(i);
  if (!planes_gathered_[i]) {
    for (std::uint32_t p = first; p < last; ++p)
      planes_[p] = membrane_plane(contacts[adjacency_.contact[p]], i);
    planes_gathered_[i] = 1;
  }
  return {planes_.data() + first, last - first};
}

namespace {

// Whether d < tolerance * (m + other_radius) for the membrane distance m of a cell with `radius`
// and `planes` along u, that is, for R and for every plane's distance along u (m is their
// minimum): decided plane by plane, stopping at the first that fails.
bool could_touch(double d, double tolerance, double radius, std::span<const MembranePlane> planes,
                 const Vec3& u, double other_radius) {
  if (!(d < tolerance * (radius + other_radius))) return false;
  for (const MembranePlane& plane : planes) {
    const double cosine = plane.normal.dot(u);
    // >= rather than !(<): a NaN distance fails neither, as std::min passes over it in m.
    if (cosine > 0 && d >= tolerance * (plane.distance / cosine + other_radius)) return false;
  }
  return true;
}

}  // namespace

double ContactSearch::movement(const CellStore& cells, std::size_t i) const {
  return (cells.position[i] - reference_position_[i]).norm();
}

void ContactSearch::rebuild_candidates(const CellStore& cells) {
  ++rebuilds_;
  const double max_radius = *std::max_element(cells.radius.begin(), cells.radius.end());
  grid_.rebuild(cells.position, 2.0 * max_radius + kSkin);
  added_.clear();
  grid_.for_each_nearby_pair([&](std::uint32_t i, std::uint32_t j) {
    const double reach = cells.radius[i] + cells.radius[j] + kSkin;
    if ((cells.position[j] - cells.position[i]).squaredNorm() < reach * reach)
      added_.emplace_back(i, j);
  });
  row_offset_.assign(1, 0);  // no old rows
  merge_rows(cells.size());
  reference_id_.assign(cells.id.begin(), cells.id.end());
  reference_position_.assign(cells.position.begin(), cells.position.end());
  reference_radius_.assign(cells.radius.begin(), cells.radius.end());
}

void ContactSearch::refresh_stale_cells(const CellStore& cells) {
  const std::size_t n = cells.size();
  // Candidates of stale cells are found again: merge_rows drops their old ones.
  added_.clear();
  // Plain pointers, so that the appends do not make the compiler reload them (as above).
  const Vec3* const position = cells.position.data();
  const double* const radius = cells.radius.data();
  const std::uint8_t* const stale = stale_.data();
  const double* const slack = slack_.data();
  // Both references are reset to now for a stale pair; an up-to-date partner keeps its own
  // reference, so the margin covers its slack since.
  const auto margin_of = [&](std::uint32_t j) { return stale[j] ? kSkin : kSkin + slack[j]; };
  // Every partner's share of a reach tested below is at most the largest R_j + margin_j, so
  // cell i's partners lie within R_i + that (with room for rounding): a cell of the usual size
  // searches a box fitted to its own reach, not to the largest cell's.
  double partner_share = 0;
  for (std::uint32_t j = 0; j < n; ++j)
    partner_share = std::max(partner_share, radius[j] + margin_of(j));
  const auto search_reach = [&](double radius_i) {
    return (radius_i + partner_share) * 1.01 + 1.0;
  };
  const double max_radius = *std::max_element(cells.radius.begin(), cells.radius.end());
  grid_.rebuild(cells.position, search_reach(max_radius) / kBucketsPerReach);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!stale[i]) continue;
    const Vec3 position_i = position[i];
    const double radius_i = radius[i];
    grid_.for_each_within(position_i, search_reach(radius_i), [&](std::uint32_t j) {
      if (j == i || (stale[j] && j < i)) return;  // a stale pair is added once, by its lower cell
      const double reach = radius_i + radius[j] + margin_of(j);
      if ((position[j] - position_i).squaredNorm() < reach * reach)
        added_.emplace_back(std::min(i, j), std::max(i, j));
    });
  }
  merge_rows(n);
  reference_id_.resize(n);
  reference_position_.resize(n);
  reference_radius_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!stale_[i]) continue;
    reference_id_[i] = cells.id[i];
    reference_position_[i] = cells.position[i];
    reference_radius_[i] = cells.radius[i];
  }
}

void ContactSearch::remove_cells(const std::vector<std::uint8_t>& keep) {
  const std::size_t referenced = reference_id_.size();  // the cells of the last search
  if (referenced == 0 || keep.size() < referenced) {
    reference_id_.clear();  // not the cells of the last search: the next one rebuilds
    row_offset_.assign(1, 0);
    row_partner_.clear();
    return;
  }
  constexpr std::uint32_t kGone = UINT32_MAX;
  new_index_.resize(referenced);
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < referenced; ++i) new_index_[i] = keep[i] ? next++ : kGone;
  // The renumbering keeps order, so a row's partners stay above its cell, and rows and
  // partners only move down: the rows are renumbered in place.
  const std::size_t rows = row_offset_.size() - 1;  // == referenced
  std::uint32_t out = 0, kept_rows = 0, first = row_offset_[0];
  for (std::size_t i = 0; i < rows; ++i) {
    const std::uint32_t last = row_offset_[i + 1];
    if (new_index_[i] != kGone) {
      row_offset_[kept_rows++] = out;
      for (std::uint32_t q = first; q < last; ++q) {
        const std::uint32_t j = new_index_[row_partner_[q]];
        row_partner_[out] = j;
        out += j != kGone;
      }
    }
    first = last;
  }
  row_offset_[kept_rows] = out;
  row_offset_.resize(kept_rows + 1);
  row_partner_.resize(out);
  compact(reference_id_, keep);
  compact(reference_position_, keep);
  compact(reference_radius_, keep);
}

void ContactSearch::merge_rows(std::size_t n) {
  // The added pairs as rows of their own, by counting sort.
  added_offset_.assign(n + 1, 0);
  for (const auto& pair : added_) ++added_offset_[pair.first + 1];
  for (std::size_t i = 0; i < n; ++i) added_offset_[i + 1] += added_offset_[i];
  added_partner_.resize(added_.size());
  row_fill_.assign(added_offset_.begin(), added_offset_.end() - 1);
  for (const auto& [i, j] : added_) added_partner_[row_fill_[i]++] = j;
  // Row by row: the old row without its stale pairs, then the added ones.
  const std::size_t old_rows = row_offset_.size() - 1;
  const std::uint8_t* const stale = stale_.data();
  next_offset_.resize(n + 1);
  next_partner_.resize(row_partner_.size() + added_.size());
  std::uint32_t out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    next_offset_[i] = out;
    if (i < old_rows && !stale[i]) {
      for (std::uint32_t q = row_offset_[i]; q < row_offset_[i + 1]; ++q) {
        const std::uint32_t j = row_partner_[q];
        next_partner_[out] = j;
        out += !stale[j];
      }
    }
    for (std::uint32_t q = added_offset_[i]; q < added_offset_[i + 1]; ++q)
      next_partner_[out++] = added_partner_[q];
  }
  next_offset_[n] = out;
  next_partner_.resize(out);
  row_offset_.swap(next_offset_);
  row_partner_.swap(next_partner_);
}

void ContactSearch::find_new_contacts(const CellStore& cells, std::vector<Contact>& contacts,
                                      const WorldParams& params) {
  const std::size_t n = cells.size();
  if (n < 2) {
    reference_id_.clear();  // forces a rebuild once there are two cells
    adjacency_.rebuild(contacts, n);
    adjacency_contacts_ = contacts.size();
    return;
  }
  const std::size_t old_count = reference_id_.size();
  bool rebuild = old_count == 0 || n < old_count ||
                 !std::equal(reference_id_.begin(), reference_id_.end(), cells.id.begin());
  if (!rebuild) {
    // Daughters appended since are stale by birth; the others when they drifted too far.
    stale_.assign(n, 1);
    slack_.assign(n, 0.0);
    std::size_t stale_count = n - old_count;
    for (std::size_t i = 0; i < old_count; ++i) {
      const double moved = movement(cells, i);
      const double change = cells.radius[i] - reference_radius_[i];
      stale_[i] = 2.0 * (moved + std::max(0.0, change)) > kSkin;
      slack_[i] = moved + std::max(0.0, -change);
      stale_count += stale_[i];
    }
    if (stale_count * 4 > n)
      rebuild = true;
    else if (stale_count > 0)
      refresh_stale_cells(cells);
  }
  if (rebuild) rebuild_candidates(cells);

  adjacency_.rebuild(contacts, n);
  adjacency_contacts_ = contacts.size();
  const double tolerance = params.mechanics.contact_tolerance;
  found_.clear();
  // Cell by cell: its partners are marked once, so that "already in contact" is one load per
  // candidate, and a candidate is rejected by one well-predicted branch (most are either apart
  // or in contact already).
  constexpr std::uint32_t kNoMark = UINT32_MAX;
  partner_mark_.assign(n, kNoMark);
  planes_.resize(adjacency_.contact.size());
  planes_gathered_.assign(n, 0);
  // Plain pointers: the loop's appends and plane gathers could otherwise alias them for the
  // compiler, which would then reload every one per candidate.
  const Vec3* const position = cells.position.data();
  const double* const radius = cells.radius.data();
  const std::uint32_t* const partner = row_partner_.data();
  std::uint32_t* const mark = partner_mark_.data();
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t first = row_offset_[i], last = row_offset_[i + 1];
    if (first == last) continue;
    for (std::uint32_t p = adjacency_.begin(i); p < adjacency_.end(i); ++p)
      mark[adjacency_.partner[p]] = i;
    const Vec3 position_i = position[i];
    const double radius_i = radius[i];
    for (std::uint32_t q = first; q < last; ++q) {
      const std::uint32_t j = partner[q];
      const Vec3 delta = position[j] - position_i;
      const double reach = radius_i + radius[j];
      const double d2 = delta.squaredNorm();
      if ((d2 >= reach * reach) | (mark[j] == i)) continue;
      const double d = std::sqrt(d2);
      const Vec3 u = d > kCoincidentDistance ? Vec3(delta / d) : Vec3::UnitY();
      // j's membrane distance is at most R_j, and the test is monotonic in it: when even R_j
      // cannot make the pair touch, j's planes need not be read. The same holds for each of the
      // values whose minimum is i's membrane distance (rounding is monotonic): the first that
      // fails the test rejects the pair, and the rest need not be computed.
      const std::span<const MembranePlane> planes_i = planes_of(i, contacts);
      if (tolerance > 0 && !could_touch(d, tolerance, radius_i, planes_i, u, radius[j])) continue;
      const double membrane_i = membrane_distance(radius_i, planes_i, u);
      const double membranes =
          membrane_i + membrane_distance(radius[j], planes_of(j, contacts), -u);
      if (d < tolerance * membranes) found_.emplace_back(i, j);
    }
  }
  // Creation order must not depend on the order of the candidates.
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
