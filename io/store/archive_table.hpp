// A novelty archive in native HDF5 columns (group `archive`): descriptor (A x D), genome (the id
// of the individual whose behaviour it is) and generation (the generation whose scoring added
// it), one row per entry in insertion order. A run file appends the entries as the archive grows;
// a checkpoint holds the whole archive.
#pragma once

#include <cstddef>
#include <vector>

#include "evo/novelty.hpp"
#include "io/h5/group.hpp"

namespace benthic::h5 {

class ArchiveTable {
 public:
  // An empty group `archive` of extendible columns.
  static ArchiveTable create(const Group& parent, std::size_t dimension);
  // A group `archive` holding `archive` in fixed-size contiguous datasets (a checkpoint's).
  static void write(const Group& parent, const NoveltyArchive& archive, std::size_t dimension);
  static ArchiveTable open(const Group& parent);

  std::size_t rows() const;
  // StoreError naming the first column that is missing or holds fewer than `rows` entries.
  void check_columns(std::size_t rows) const;
  std::size_t dimension() const;

  // Appends the entries of `archive` this table does not hold yet (from rows() on). StoreError
  // when the archive is shorter than the table or its dimension differs.
  void append_new(const NoveltyArchive& archive);
  // The first `count` entries as an archive.
  NoveltyArchive read(std::size_t count) const;
  NoveltyArchive read() const { return read(rows()); }
  std::vector<std::int32_t> generations() const;
  void truncate(std::size_t rows);

 private:
  explicit ArchiveTable(Group group) : group_(std::move(group)) {}
  Group group_;
};

}  // namespace benthic::h5
