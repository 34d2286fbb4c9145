// The HDF5 readers, one target per kind of stored file (BENTHIC_FUZZ_READER, set by CMake):
// run file (header, statistics, every generation, the archive, as `info`, `compare` and `replay`
// read it), checkpoint (as `resume` reads it, checksum included), experiment file (and the job it
// stores), trajectory. The bytes are written to a file first: the readers take paths, as the
// commands do. A damaged file must be a StoreError (or the job's JobFileError, or a stored
// genome's GenomeFileError), never a crash.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "io/genome/genome_file.hpp"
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
  } catch (const benthic::StoreError&) {
  } catch (const benthic::JobFileError&) {
  } catch (const benthic::GenomeFileError&) {
  }
  return 0;
}
