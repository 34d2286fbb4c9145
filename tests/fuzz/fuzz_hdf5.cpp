// The HDF5 readers, one target per kind of stored file (BENTHIC_FUZZ_READER, set by CMake):
// run file (header, statistics, every generation, the archive, as `info`, `compare` and `replay`
// read it), checkpoint (as `resume` reads it, checksum included), experiment file (and the job it
// stores), trajectory. The bytes are written to a file first: the readers take paths, as the
// commands do. A damaged file must be a StoreError (or the job's JobFileError, or a stored
// genome's GenomeFileError), never a crash.
//
// The readers run the library in a child process first (io/h5/isolation.hpp), so a crash there
// is a StoreError here, as it is for a user. The child says where it crashed: in benthic's own
// reading code it is a crash of this target (the input is kept as the driver keeps a crash's);
// in libhdf5 (fuzzing found such files), or where is not known, or a read that hung, the input
// is kept apart as isolated-READER-ENDING-HASH.h5 in the working directory, with a line on
// stderr naming the frame, and the run goes on. A crash in glibc's allocator on a damaged heap
// (ENDING heap-damaged) does not say whose code damaged it: tools/fuzz.sh reads those inputs
// again with the AddressSanitizer build of the target, which stops at the bad access itself.
#include <unistd.h>

#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <string>

#include "io/genome/genome_file.hpp"
#include "io/h5/isolation.hpp"
#include "io/h5/store_error.hpp"
#include "io/job/job_errors.hpp"
#include "io/job/job_file.hpp"
#include "io/store/checkpoint.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/run_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace {

const std::filesystem::path& scratch_file() {
  static const std::filesystem::path path = [] {
    const std::filesystem::path shm = "/dev/shm";
    std::error_code error;
    const std::filesystem::path dir =
        std::filesystem::is_directory(shm, error) ? shm : std::filesystem::temp_directory_path();
    return dir / ("benthic_fuzz_" + std::string(BENTHIC_FUZZ_READER) + "_" +
                  std::to_string(::getpid()) + ".h5");
  }();
  static const struct RemovedAtExit {
    ~RemovedAtExit() {
      std::error_code ignored;
      std::filesystem::remove(path, ignored);
    }
  } removed_at_exit;
  return path;
}

void read_as_run_file(const std::filesystem::path& path) {
  const benthic::RunFile file = benthic::RunFile::open(path, benthic::h5::Access::read_only);
  const benthic::RunFileHeader header = file.header();
  benthic::job_from_json(header.job_json, "stored job");
  const int done = file.generations_done();
  file.statistics();
  for (int g = 0; g < done && g < 64; ++g) file.generation(g);
  file.archive();
}

void read_as_checkpoint(const std::filesystem::path& path) {
  const benthic::Checkpoint c = benthic::read_checkpoint(path);
  benthic::job_from_json(c.job_json, "stored job");
}

void read_as_experiment_file(const std::filesystem::path& path) {
  const benthic::ExperimentRecord record = benthic::read_experiment_file(path);
  benthic::job_from_json(record.job_json, "stored job");
}

void read_as_trajectory(const std::filesystem::path& path) {
  benthic::read_trajectory(path);
}

// The input that crashed or hung the reading child, kept under a name made of its content (the
// same input found twice is one file).
void keep_isolated_input(const std::uint8_t* data, std::size_t size,
                         const benthic::h5::IsolatedReadError& error) {
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ data[i]) * 1099511628211ull;
  using Ending = benthic::h5::IsolatedReadError::Ending;
  const char* ending = error.ending() == Ending::library_crashed ? "hdf5-crashed"
                       : error.ending() == Ending::heap_damaged  ? "heap-damaged"
                       : error.ending() == Ending::hung          ? "hung"
                                                                 : "died";
  char name[128];
  std::snprintf(name, sizeof name, "isolated-%s-%s-%016" PRIx64 ".h5", BENTHIC_FUZZ_READER, ending,
                hash);
  if (std::FILE* out = std::fopen(name, "wb")) {
    if (size > 0) std::fwrite(data, 1, size, out);
    std::fclose(out);
  }
  std::fprintf(stderr, "isolated: %s (%s)\n", name, error.problem().c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& path = scratch_file();
  {
    std::FILE* out = std::fopen(path.c_str(), "wb");
    if (!out) return 0;
    if (size > 0) std::fwrite(data, 1, size, out);
    std::fclose(out);
  }
  const std::string reader = BENTHIC_FUZZ_READER;
  try {
    if (reader == "run_file") read_as_run_file(path);
    if (reader == "checkpoint") read_as_checkpoint(path);
    if (reader == "experiment_file") read_as_experiment_file(path);
    if (reader == "trajectory") read_as_trajectory(path);
  } catch (const benthic::h5::IsolatedReadError& error) {
    if (error.ending() == benthic::h5::IsolatedReadError::Ending::benthic_crashed) {
      std::fprintf(stderr, "%s\n", error.what());
      std::abort();  // benthic's own code crashed on this input: a crash of this target
    }
    keep_isolated_input(data, size, error);
  } catch (const benthic::StoreError&) {
  } catch (const benthic::JobFileError&) {
  } catch (const benthic::GenomeFileError&) {
  }
  return 0;
}
