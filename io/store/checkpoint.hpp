// Checkpoints: everything a run needs to continue exactly (DESIGN.md, "Bit-exact resume"), one
// HDF5 file per checkpoint, `checkpoints/<run>/gen-NNNNN.ckpt.h5`, NNNNN being the generation of
// the population it holds (RunState::generation: the generations already done).
//
// What is stored: the RunSpec, the RunState (generation, population with evaluations, novelty
// and lineage, archive, next id) and the job as JSON, which resume compares with the job it is
// asked to continue. No random generator state is needed: every random stream of the GA is a pure
// function of (run seed, purpose, generation, index) (engine/core/random.hpp) and an evaluation's
// of (world seed, genome hash, cell id), so the RunState determines everything that follows.
//
// Writing is crash-safe: a temporary file beside the target is written, its checksum stored,
// flushed, closed, fsync'ed, renamed over the target and the directory fsync'ed. A checkpoint
// carries a format version (`schema_version`) and a 64-bit FNV-1a checksum of its content
// (h5::content_checksum, every dataset and attribute but `checksum`), verified on reading.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "evo/run.hpp"

namespace benthic {

inline constexpr const char* kCheckpointSchema = "benthic-checkpoint";
inline constexpr int kCheckpointFormatVersion = 1;

// What a checkpoint is written from: the run's own state, by reference, so that saving one
// copies neither the population nor the archive (an Nm2 archive is 2,000 doubles an entry).
struct CheckpointContent {
  const RunSpec& spec;
  const RunState& state;
  const std::string& job_json;
  std::size_t descriptor_dimension;
  const std::string& program_version;
};

struct Checkpoint {
  RunSpec spec;
  RunState state;
  std::string job_json;                  // the job the run was made with (job_to_json)
  std::size_t descriptor_dimension = 0;  // values of every descriptor of the run
  std::string program_version;
  CheckpointContent content() const {
    return {spec, state, job_json, descriptor_dimension, program_version};
  }
};

// `directory`/gen-NNNNN.ckpt.h5.
std::filesystem::path checkpoint_path(const std::filesystem::path& directory, int generation);

// Writes `checkpoint` to `path` crash-safely (see above).
void write_checkpoint(const std::filesystem::path& path, const CheckpointContent& checkpoint);

// Reads a checkpoint, verifying its schema, format version and checksum. StoreError naming the
// file and what is wrong when it is missing, truncated, damaged, or not a checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& path);

// The checkpoints in `directory` (files named gen-NNNNN.ckpt.h5), oldest first.
struct CheckpointFile {
  int generation = 0;
  std::filesystem::path path;
};
std::vector<CheckpointFile> list_checkpoints(const std::filesystem::path& directory);

// Writes the checkpoint of `checkpoint.state.generation` into `directory` (created if needed),
// then removes the oldest checkpoints beyond the newest `kept`.
void save_checkpoint(const std::filesystem::path& directory, const CheckpointContent& checkpoint,
                     int kept);
// Removes all but the newest `kept` checkpoints of a run (at least one stays). A kill between a
// checkpoint's rename and this pruning leaves one too many; resume prunes again.
void keep_newest_checkpoints(const std::filesystem::path& directory, int kept);

// The newest checkpoint in `directory` of a generation <= max_generation that reads back whole.
// Each newer one that is damaged is skipped and named in `warnings` with what is wrong.
struct CheckpointSearch {
  std::optional<Checkpoint> checkpoint;
  std::filesystem::path path;
  std::vector<std::string> warnings;
};
CheckpointSearch find_newest_checkpoint(const std::filesystem::path& directory,
                                        int max_generation = std::numeric_limits<int>::max());

}  // namespace benthic
