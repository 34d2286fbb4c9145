#include "io/store/archive_table.hpp"

#include <algorithm>
#include <string>

#include "io/store/column_checks.hpp"

namespace benthic::h5 {

ArchiveTable ArchiveTable::create(const Group& parent, std::size_t dimension) {
  Group group = parent.create_group("archive");
  group.create_table<double>("descriptor", dimension);
  group.create_column<std::uint64_t>("genome");
  group.create_column<std::int32_t>("generation");
  return ArchiveTable(std::move(group));
}

void ArchiveTable::write(const Group& parent, const NoveltyArchive& archive,
                         std::size_t dimension) {
  if (!archive.empty() && archive.dimension() != dimension)
    parent.reject("cannot store an archive of dimension " + std::to_string(archive.dimension()) +
                  " as " + std::to_string(dimension));
  std::vector<double> descriptors;  // one copy, reserved whole: the archive may be large
  descriptors.reserve(archive.size() * dimension);
  std::vector<std::uint64_t> genomes;
  std::vector<std::int32_t> generations;
  for (std::size_t i = 0; i < archive.size(); ++i) {
    const ArchiveEntry entry = archive.entry(i);
    descriptors.insert(descriptors.end(), entry.descriptor.begin(), entry.descriptor.end());
    genomes.push_back(value_of(entry.genome));
    generations.push_back(entry.generation);
  }
  const Group group = parent.create_group("archive");
  group.write_array("descriptor", std::span<const double>(descriptors),
                    {archive.size(), dimension});
  group.write_array("genome", std::span<const std::uint64_t>(genomes));
  group.write_array("generation", std::span<const std::int32_t>(generations));
}

ArchiveTable ArchiveTable::open(const Group& parent) {
  return ArchiveTable(parent.open_group("archive"));
}

void ArchiveTable::check_columns(std::size_t rows) const {
  for (const char* name : {"descriptor", "genome", "generation"})
    require_column_rows(group_, name, rows, "archive entries");
}

std::size_t ArchiveTable::rows() const {
  return group_.open_dataset("generation").rows();
}

std::size_t ArchiveTable::dimension() const {
  return group_.open_dataset("descriptor").row_width();
}

void ArchiveTable::append_new(const NoveltyArchive& archive) {
  const std::size_t stored = rows();
  if (archive.size() < stored)
    group_.reject("holds " + std::to_string(stored) + " entries, more than the archive's " +
                  std::to_string(archive.size()));
  if (archive.size() == stored) return;
  if (archive.dimension() != dimension())
    group_.reject("cannot store descriptors of " + std::to_string(archive.dimension()) +
                  " values in a table of " + std::to_string(dimension()));
  std::vector<double> descriptors;
  descriptors.reserve((archive.size() - stored) * archive.dimension());
  std::vector<std::uint64_t> genomes;
  std::vector<std::int32_t> generations;
  for (std::size_t i = stored; i < archive.size(); ++i) {
    const ArchiveEntry entry = archive.entry(i);
    descriptors.insert(descriptors.end(), entry.descriptor.begin(), entry.descriptor.end());
    genomes.push_back(value_of(entry.genome));
    generations.push_back(entry.generation);
  }
  const std::size_t added = archive.size() - stored;
  group_.open_dataset("descriptor").append_rows(std::span<const double>(descriptors), added);
  group_.open_dataset("genome").append(genomes);
  group_.open_dataset("generation").append(generations);  // last: rows() counts complete rows
}

NoveltyArchive ArchiveTable::read(std::size_t count) const {
  const Dataset descriptor_column = group_.open_dataset("descriptor");
  const std::size_t width = descriptor_column.row_width();
  const auto genomes = group_.open_dataset("genome").read_rows<std::uint64_t>(0, count);
  const auto generations = group_.open_dataset("generation").read_rows<std::int32_t>(0, count);
  NoveltyArchive archive;
  // A block of the archive's storage at a time: reading holds the archive once, not twice.
  for (std::size_t first = 0; first < count; first += kArchiveBlockEntries) {
    const std::size_t rows = std::min(kArchiveBlockEntries, count - first);
    const auto descriptors = descriptor_column.read_rows<double>(first, rows);
    for (std::size_t i = 0; i < rows; ++i)
      archive.add(std::span<const double>(descriptors).subspan(i * width, width),
                  GenomeId{genomes[first + i]}, generations[first + i]);
  }
  return archive;
}

std::vector<std::int32_t> ArchiveTable::generations() const {
  return group_.open_dataset("generation").read<std::int32_t>();
}

void ArchiveTable::truncate(std::size_t rows) {
  for (const std::string& name : group_.members()) group_.open_dataset(name).resize_rows(rows);
}

}  // namespace benthic::h5
