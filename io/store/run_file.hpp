// The file of one run (`runs/<condition>-<seed>.h5`): its header (the run, the job, who made
// it), then per generation the scored population, the statistics row and the archive entries
// the generation added, appended in extendible datasets. The attribute `generations_done` is
// updated after each generation's rows are all written and the file flushed, so a reader that
// honours it sees whole generations only. docs/hdf5-schema.md describes every dataset.
//
// The writer opens the file, appends one generation and closes it again: between generations
// the file is closed and consistent on disk, and a reader (h5py, `benthic info`) may open it at
// any time.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "evo/generation_stats.hpp"
#include "evo/individual.hpp"
#include "evo/novelty.hpp"
#include "evo/run.hpp"
#include "io/h5/file.hpp"
#include "io/h5/provenance.hpp"

namespace benthic {

inline constexpr const char* kRunSchema = "benthic-run";
inline constexpr int kRunSchemaVersion = 1;

struct RunFileHeader {
  RunSpec spec;
  std::string experiment;                // experiment.name
  std::string job_json;                  // the resolved job (job_to_json)
  std::size_t descriptor_dimension = 0;  // values of every stored descriptor
  h5::Provenance provenance;
};

// What makes the run file whose header is `header` another run than `expected` of the
// experiment named `experiment` made with `job_json`, as experiment.h5 lists them: "belongs to
// run survival-1 (condition survival, seed 1) of experiment 'x', not to nm0-1 (...)"; "" when it
// is that run. The jobs are compared but for evolution.generations, which resume may raise.
std::string run_identity_mismatch(const RunFileHeader& header, const RunSpec& expected,
                                  const std::string& experiment, const std::string& job_json);

// One row of a run's statistics table.
struct StatisticsRow {
  GenerationStats stats;
  double wall_seconds = 0;      // wall-clock time since the run's previous row (or start)
  std::uint64_t first_row = 0;  // the generation's first row in /individuals
  std::uint64_t rows = 0;       // its number of rows (the population size)
  friend bool operator==(const StatisticsRow&, const StatisticsRow&) = default;
};

class RunFile {
 public:
  // A new run file with no generation (an existing file is replaced).
  static RunFile create(const std::filesystem::path& path, const RunFileHeader& header);
  // StoreError naming the file when it is missing, not HDF5, damaged, or not a run file.
  // Opened for reading (a file given to info, compare, replay ...), the file is read whole in a
  // child process first, and each read below runs in a child too, which sends back what it read
  // (io/store/isolated_read.hpp): the HDF5 library never runs on the file in this process.
  static RunFile open(const std::filesystem::path& path, h5::Access access);

  const std::filesystem::path& path() const { return path_; }
  RunFileHeader header() const;
  int generations_done() const;

  // Appends the scored generation stats.generation, which must be generations_done(): its
  // population, its statistics row and the entries `archive` gained, then generations_done and a
  // flush.
  void append_generation(std::span<const Individual> population, const GenerationStats& stats,
                         double wall_seconds, const NoveltyArchive& archive);

  // Rows of the generations done.
  std::vector<StatisticsRow> statistics() const;
  // The stored population of generation `generation` (< generations_done()).
  std::vector<Individual> generation(int generation) const;
  // Generations first .. first + count - 1 (each < generations_done()), in one read.
  std::vector<std::vector<Individual>> generations(int first, int count) const;
  // visit(g, population) for every generation done, in order, read in blocks of at most
  // `rows_per_read` individuals (or one generation): for a file opened for reading, a child per
  // block rather than per generation (a child costs 10-30 ms: the fork, opening the file again).
  static constexpr std::uint64_t kRowsPerRead = 4096;
  void for_each_generation(const std::function<void(int, const std::vector<Individual>&)>& visit,
                           std::uint64_t rows_per_read = kRowsPerRead) const;
  // The archive as it was after the last generation done.
  NoveltyArchive archive() const;

  // Keeps generations 0 .. generations - 1 and removes everything written after them (rows of
  // later generations, and whatever an interrupted append left), so that appending continues
  // exactly as if they had never been written.
  void truncate(int generations);

  // Replaces the stored job (resume's changed evolution.generations).
  void replace_job(const std::string& job_json);

  void close() {
    if (file_) file_->close();
  }

 private:
  explicit RunFile(h5::File file) : path_(file.file()), file_(std::move(file)) {}
  RunFile(std::filesystem::path path, int generations_done)
      : path_(std::move(path)), generations_done_(generations_done) {}
  static RunFile open_here(const std::filesystem::path& path, h5::Access access);
  // `here` on the open file; for a file opened for reading, in a child that opens it again.
  template <class T>
  T read(const std::function<T(const RunFile&)>& here) const;
  // The open file, to change it: a StoreError for a file opened for reading.
  h5::File& writable();
  std::vector<StatisticsRow> statistics(std::size_t count) const;
  std::vector<Individual> generation_here(int generation) const;

  std::filesystem::path path_;
  std::optional<h5::File> file_;  // opened for writing, or in a reading child
  int generations_done_ = 0;      // opened for reading: as the child read it when opening
};

// The run file of a running job, kept whole whatever instant the job is killed at (kill -9
// included). HDF5 changes a file in place, and a process killed while it appends can leave any
// generation's rows damaged; so every change is made twice, first to the run file, then to its
// mirror `NAME.h5.mirror`, each under a marker file (`NAME.h5.writing`,
// `NAME.h5.mirror.writing`) that exists only while that copy is being changed. At any instant
// at least one copy is whole and unmarked; recover() replaces a marked (or unreadable) copy by
// the other. A finished run drops its mirror; resuming it makes a new one.
class MirroredRunFile {
 public:
  explicit MirroredRunFile(std::filesystem::path path) : path_(std::move(path)) {}

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path mirror() const;
  // The copy a reader of a running job should open now: the run file, or the mirror while the
  // run file is being changed (its marker exists) and the mirror is not.
  std::filesystem::path readable_copy() const;

  // New empty copies.
  void create(const RunFileHeader& header) const;
  // Makes both copies whole and equal-or-one-generation-apart again after a kill; returns what it
  // repaired ("" when nothing needed it). StoreError when neither copy is usable.
  std::string recover() const;

  void append_generation(std::span<const Individual> population, const GenerationStats& stats,
                         double wall_seconds, const NoveltyArchive& archive) const;
  void truncate(int generations) const;
  void replace_job(const std::string& job_json) const;
  // The generations both copies hold.
  int generations_done() const;
  // The run is finished: nothing changes it any more, the mirror goes.
  void finish() const;

 private:
  // Applies `change` to the run file, then to its mirror, each under its marker.
  void change_both(const std::function<void(RunFile&)>& change) const;

  std::filesystem::path path_;
};

}  // namespace benthic
