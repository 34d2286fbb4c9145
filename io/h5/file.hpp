// An HDF5 file, as the group at its root. Opening checks, before the library is asked, that the
// file exists and is HDF5 at all, so that the message says what is wrong ("not an HDF5 file",
// "damaged HDF5 file (...)") and names the file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "io/h5/group.hpp"

namespace benthic::h5 {

enum class Access { read_only, read_write };

class File : public Group {
 public:
  // A new file (an existing one is replaced) whose strings are stored as `strings` says.
  static File create(const std::filesystem::path& path,
                     StringStorage strings = StringStorage::variable);
  static File open(const std::filesystem::path& path, Access access);

  // Writes every buffered change to the operating system.
  void flush() const;
  // Closes the file, reporting a failure (the destructor closes quietly). Every group and dataset
  // opened from it must be closed first.
  void close();

 private:
  using Group::Group;
};

// The `schema` attribute of a file's root ("benthic-run", ...), nullopt when it has none.
std::optional<std::string> schema_of(const File& file);

// The file opened read-only after checking that its root attribute `schema` is `expected`
// and `schema_version` at most `max_version`: a foreign or newer file is refused by name.
File open_schema(const std::filesystem::path& path, const std::string& expected, int max_version,
                 Access access = Access::read_only);

}  // namespace benthic::h5
