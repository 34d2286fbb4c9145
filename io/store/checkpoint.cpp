#include "io/store/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <regex>

#include "io/h5/atomic_file.hpp"
#include "io/h5/attribute.hpp"
#include "io/h5/checksum.hpp"
#include "io/h5/file.hpp"
#include "io/store/archive_table.hpp"
#include "io/store/isolated_read.hpp"
#include "io/store/population_table.hpp"
#include "io/store/run_identity.hpp"

namespace benthic {
namespace {

using h5::read_attribute;
using h5::write_attribute;

bool is_checksum(const std::string& path) {
  return path == "/@checksum";
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& directory, int generation) {
  char name[64];
  std::snprintf(name, sizeof name, "gen-%05d.ckpt.h5", generation);
  return directory / name;
}

void write_checkpoint(const std::filesystem::path& path, const CheckpointContent& checkpoint) {
  const std::filesystem::path temporary = h5::temporary_path(path);
  {
    // Every byte of a checkpoint is covered by a checksum: HDF5's own (metadata), or the
    // checkpoint's (its datasets, contiguous, and its strings, fixed-length).
    h5::File file = h5::File::create(temporary, h5::StringStorage::fixed);
    write_attribute(file, "schema", kCheckpointSchema);
    write_attribute(file, "schema_version", std::int32_t{kCheckpointFormatVersion});
    write_attribute(file, "program_version", checkpoint.program_version);
    write_run_identity(file, {checkpoint.spec, checkpoint.descriptor_dimension});
    write_attribute(file, "generation", std::int32_t{checkpoint.state.generation});
    write_attribute(file, "next_id", value_of(checkpoint.state.next_id));
    file.write_scalar<std::string>("job", checkpoint.job_json);
    h5::PopulationTable::write(file, checkpoint.state.generation, checkpoint.state.population,
                               checkpoint.descriptor_dimension);
    h5::ArchiveTable::write(file, checkpoint.state.archive, checkpoint.descriptor_dimension);
    // Computed from what the file holds, read back: it also proves the content readable.
    file.flush();
    write_attribute(file, "checksum", h5::content_checksum(file, is_checksum));
    file.close();
  }
  h5::commit_file(temporary, path, h5::Durability::disk);
}

static Checkpoint read_checkpoint_here(const std::filesystem::path& path) {
  const h5::File file = h5::open_schema(path, kCheckpointSchema, kCheckpointFormatVersion);
  const auto stored = read_attribute<std::uint64_t>(file, "checksum");
  const std::uint64_t actual = h5::content_checksum(file, is_checksum);
  if (stored != actual) {
    char text[128];
    std::snprintf(text, sizeof text, "damaged: checksum %016llx, content gives %016llx",
                  static_cast<unsigned long long>(stored), static_cast<unsigned long long>(actual));
    throw StoreError(path, "", text);
  }
  Checkpoint checkpoint;
  checkpoint.program_version = read_attribute<std::string>(file, "program_version");
  const RunIdentity identity = read_run_identity(file);
  checkpoint.spec = identity.spec;
  checkpoint.descriptor_dimension = identity.descriptor_dimension;
  checkpoint.state.generation = read_attribute<std::int32_t>(file, "generation");
  checkpoint.state.next_id = GenomeId{read_attribute<std::uint64_t>(file, "next_id")};
  checkpoint.job_json = file.read_scalar<std::string>("job");
  const h5::PopulationTable population = h5::PopulationTable::open(file);
  checkpoint.state.population = population.read(0, population.rows());
  checkpoint.state.archive = h5::ArchiveTable::open(file).read();
  return checkpoint;
}

// The file read in a child process, which sends back what it read (io/store/isolated_read.hpp):
// a file that crashes the HDF5 library is a StoreError here.
Checkpoint read_checkpoint(const std::filesystem::path& path) {
  return read_isolated<Checkpoint>(path, [&] { return read_checkpoint_here(path); });
}

std::vector<CheckpointFile> list_checkpoints(const std::filesystem::path& directory) {
  static const std::regex name("gen-([0-9]+)\\.ckpt\\.h5");
  std::vector<CheckpointFile> found;
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) return found;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    std::smatch match;
    const std::string file_name = entry.path().filename().string();
    if (std::regex_match(file_name, match, name))
      found.push_back({std::stoi(match[1].str()), entry.path()});
  }
  std::sort(found.begin(), found.end(), [](const CheckpointFile& a, const CheckpointFile& b) {
    return a.generation < b.generation;
  });
  return found;
}

void save_checkpoint(const std::filesystem::path& directory, const CheckpointContent& checkpoint,
                     int kept) {
  std::filesystem::create_directories(directory);
  write_checkpoint(checkpoint_path(directory, checkpoint.state.generation), checkpoint);
  keep_newest_checkpoints(directory, kept);
}

void keep_newest_checkpoints(const std::filesystem::path& directory, int kept) {
  std::vector<CheckpointFile> all = list_checkpoints(directory);
  const std::size_t keep = static_cast<std::size_t>(std::max(kept, 1));
  for (std::size_t i = 0; i + keep < all.size(); ++i) std::filesystem::remove(all[i].path);
}

CheckpointSearch find_newest_checkpoint(const std::filesystem::path& directory,
                                        int max_generation) {
  CheckpointSearch search;
  std::vector<CheckpointFile> all = list_checkpoints(directory);
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    if (it->generation > max_generation) continue;
    try {
      search.checkpoint = read_checkpoint(it->path);
      search.path = it->path;
      if (search.checkpoint->state.generation != it->generation)
        throw StoreError(it->path, "",
                         "holds generation " + std::to_string(search.checkpoint->state.generation) +
                             ", not the one its name says");
      return search;
    } catch (const StoreError& e) {
      search.checkpoint.reset();
      search.warnings.push_back(std::string("checkpoint skipped: ") + e.what());
    }
  }
  return search;
}

}  // namespace benthic
