// One writer per experiment directory.
#pragma once

#include <filesystem>

namespace benthic {

// An exclusive lock on an experiment directory, held while a process writes it (flock: released
// by the kernel when the process dies, kill -9 included).
class DirectoryLock {
 public:
  explicit DirectoryLock(const std::filesystem::path& lock_file);
  ~DirectoryLock();
  DirectoryLock(DirectoryLock&& other) noexcept;
  DirectoryLock& operator=(DirectoryLock&&) = delete;
  DirectoryLock(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace benthic
