#include "engine/mechanics/contact.hpp"

namespace benthic {

namespace {

std::uint64_t pair_key(const Contact& c) {
  return std::uint64_t{c.a} << 32 | c.b;
}

}  // namespace

bool ContactAdjacency::built_from(const std::vector<Contact>& contacts,
                                  std::size_t cell_count) const {
  if (cell_count != built_cells_ || contacts.size() != built_pairs_.size()) return false;
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (pair_key(contacts[k]) != built_pairs_[k]) return false;
  return true;
}

void ContactAdjacency::rebuild(const std::vector<Contact>& contacts, std::size_t cell_count) {
  // The lists depend only on the count and on each contact's pair.
  if (built_from(contacts, cell_count)) return;
  built_cells_ = cell_count;
  built_pairs_.resize(contacts.size());
  offset.assign(cell_count + 1, 0);
  if (contacts.empty()) {  // every cell alone (a seed): nothing to count or place
    contact.clear(), partner.clear();
    return;
  }
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Contact& c = contacts[k];
    ++offset[c.a + 1], ++offset[c.b + 1];
    built_pairs_[k] = pair_key(c);
  }
  for (std::size_t i = 0; i < cell_count; ++i) offset[i + 1] += offset[i];
  contact.resize(offset[cell_count]);
  partner.resize(offset[cell_count]);
  std::vector<std::uint32_t>& fill = fill_scratch;
  fill.assign(offset.begin(), offset.end() - 1);
  for (std::uint32_t k = 0; k < contacts.size(); ++k) {
    const std::uint32_t a = contacts[k].a, b = contacts[k].b;
    partner[fill[a]] = b;
    contact[fill[a]++] = k;
    partner[fill[b]] = a;
    contact[fill[b]++] = k;
  }
}

void remap_contacts(std::vector<Contact>& contacts, const std::vector<std::uint8_t>& keep_cell) {
  std::vector<std::uint32_t> new_index(keep_cell.size());
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < keep_cell.size(); ++i) new_index[i] = keep_cell[i] ? next++ : 0;
  std::size_t out = 0;
  for (const Contact& c : contacts) {
    if (!keep_cell[c.a] || !keep_cell[c.b]) continue;
    Contact kept = c;
    kept.a = new_index[c.a];
    kept.b = new_index[c.b];
    contacts[out++] = kept;
  }
  contacts.resize(out);
}

}  // namespace benthic
