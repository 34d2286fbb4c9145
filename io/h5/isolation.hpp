// Reading a damaged HDF5 file can crash the HDF5 library itself: fuzzing (tests/fuzz) found
// files on which Debian 12's libhdf5 1.10.8 writes out of bounds while iterating dense link
// storage or reading a variable-length string from the global heap (SIGSEGV, or heap damage
// that aborts later). Nothing benthic checks first can rule that out, so a reader that takes a
// file from the user reads it once in a child process: if the child dies, the file is refused
// with a StoreError. The child sends back what it read: the process itself never runs the library
// on a file given to it.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "io/h5/store_error.hpp"

namespace benthic::h5 {

// What read_in_child throws when the child did not finish: a StoreError, with how it ended
// (io/h5/crash_site.hpp tells the library's crashes from benthic's own; the fuzz targets count
// a crash in benthic's code as a crash of theirs, and keep the others' inputs apart).
class IsolatedReadError : public StoreError {
 public:
  enum class Ending {
    library_crashed,  // in the HDF5 library: the file is damaged
    benthic_crashed,  // in benthic's own reading code: a bug
    heap_damaged,     // in glibc's allocator, on a heap damaged before: by whom is not known
    died,             // killed, or a sanitizer's exit: where is not known
    hung,             // did not finish in time (then killed)
  };
  IsolatedReadError(const std::filesystem::path& file, Ending ending, const std::string& problem)
      : StoreError(file, "", problem), ending_(ending) {}
  Ending ending() const { return ending_; }

 private:
  Ending ending_;
};

inline constexpr double kBaseReadSeconds = 60;

// The time a child may take to read any file before the part that grows with its size:
// BENTHIC_HDF5_READ_SECONDS if set (a StoreError naming it if it is not a positive number), else
// kBaseReadSeconds.
double base_read_seconds();

// Runs `read` in a forked child process and returns the bytes it returned: the caller decodes
// them (io/store/isolated_read.hpp), so the library never runs on the file in this process, not
// even after the child finished. A read whose damage the child's heap check cannot see (a block
// still in use, libhdf5's own free lists among them) thus stays in the child: fuzzing found a fuzz
// target's own process damaged that way by a file its child had read without a crash, and every
// child forked after it dying in free (docs/bad-input.md). An exception `read` threw is thrown
// here again: a StoreError as the same StoreError, std::bad_alloc as std::bad_alloc, any other as
// a std::runtime_error with its what().
// Throws IsolatedReadError(file, "damaged HDF5 file: reading it crashed the HDF5 library (SIGNAL
// in FRAME, ...)") when the child died in the library (other messages when it died in benthic's
// code, in the allocator on a damaged heap, or where is not known), or did not finish within
// `seconds` (then it is killed). The child writes nothing, holds none of the parent's descriptors
// (a directory lock would outlive the parent), dies with the parent and leaves with _exit.
// `seconds` 0 (the default): 60 s plus one per 5 MB of the file, far more than a whole file takes
// to read, and short enough for a user waiting on a file that makes the library loop (fuzzing found
// a trajectory whose damaged global heap does). The environment variable BENTHIC_HDF5_READ_SECONDS
// replaces the 60 s (base_read_seconds). Without a pipe or a fork, `read` runs here.
std::string read_in_child(const std::filesystem::path& file,
                          const std::function<std::string()>& read, double seconds = 0);

}  // namespace benthic::h5
