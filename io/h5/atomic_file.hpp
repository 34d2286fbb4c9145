// Replacing a file so that a reader, or a program killed at any instant (kill -9 included),
// sees either the old file or the new one whole, never a mix (DESIGN.md, "Bit-exact resume"):
// the new content is written under a temporary name beside the target, flushed, optionally
// fsync'ed, renamed over the target (atomic within a file system), and the directory fsync'ed.
#pragma once

#include <filesystem>
#include <string_view>

namespace benthic::h5 {

enum class Durability {
  // fsync of the file and its directory: survives a power cut (checkpoints, experiment.h5).
  disk,
  // rename only: survives the process being killed, which is all status.json needs.
  process,
};

// The temporary name `target` is written under: "NAME.tmp" in the same directory.
std::filesystem::path temporary_path(const std::filesystem::path& target);
// Whether `path` is such a temporary name (what a kill during a write leaves behind).
bool is_temporary_path(const std::filesystem::path& path);

// Makes the closed file `temporary` the file `target`.
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& target,
                 Durability durability);

// Writes `content` to `target` through a temporary file and commit_file.
void write_file_atomically(const std::filesystem::path& target, std::string_view content,
                           Durability durability);

}  // namespace benthic::h5
