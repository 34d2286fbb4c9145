#include "io/h5/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "io/h5/store_error.hpp"

namespace benthic::h5 {
namespace {

[[noreturn]] void system_failure(const std::filesystem::path& file, const std::string& action) {
  throw StoreError(file, "", action + ": " + std::strerror(errno));
}

void sync_path(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) system_failure(path, "cannot open to sync");
  const int status = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (status != 0) system_failure(path, "cannot sync to disk");
}

}  // namespace

namespace {
constexpr const char* kTemporarySuffix = ".tmp";
}  // namespace

std::filesystem::path temporary_path(const std::filesystem::path& target) {
  std::filesystem::path temporary = target;
  temporary += kTemporarySuffix;
  return temporary;
}

bool is_temporary_path(const std::filesystem::path& path) {
  return path.extension() == kTemporarySuffix;
}

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target,
                 Durability durability) {
  if (durability == Durability::disk) sync_path(temporary, O_RDONLY);
  if (::rename(temporary.c_str(), target.c_str()) != 0)
    system_failure(target, "cannot rename " + temporary.string() + " to it");
  if (durability == Durability::disk) {
    const std::filesystem::path directory =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    sync_path(directory, O_RDONLY | O_DIRECTORY);
  }
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content,
                           Durability durability) {
  const std::filesystem::path temporary = temporary_path(target);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) system_failure(temporary, "cannot write");
  }
  commit_file(temporary, target, durability);
}

}  // namespace benthic::h5
