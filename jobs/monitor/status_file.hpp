// DIR/status.json: the progress of an experiment, rewritten atomically (to status.json.tmp, then
// renamed over it) so that a reader — `benthic info`, `benthic watch`, a script — never sees half
// a file. Its keys are documented in docs/mpi-farm.md, "Progress".
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/store/experiment_file.hpp"

namespace benthic {

// Rates and times of this session's work (since the process started or resumed the job).
struct ProgressFigures {
  std::size_t evaluations = 0;  // genomes simulated
  double evaluations_per_second = 0;
  double elapsed_seconds = 0;
  std::optional<double> seconds_left;  // unknown before a generation was seen
};

struct RunProgressEntry {
  std::string name;  // runs/<name>.h5
  std::string condition;
  std::uint64_t seed = 0;
  std::string status;        // running, finished, stopped
  int generations_done = 0;  // scored and checkpointed
  std::optional<double> best_so_far;
  std::optional<int> best_generation;
  ProgressFigures figures;
};

struct ExperimentProgress {
  std::string experiment;
  std::string state;  // running, finished, stopped
  std::string updated;
  int generations = 0;
  std::size_t runs_done = 0;
  int generations_done = 0;   // of every run together
  int generations_total = 0;  // every run's evolution.generations together
  ProgressFigures figures;
  std::vector<RunProgressEntry> runs;
};

// The progress of `record` as its table of runs says, with no rates (before a session's first
// generation).
ExperimentProgress progress_of_record(const ExperimentRecord& record, const std::string& state);

// status.json's content.
nlohmann::ordered_json status_json(const ExperimentProgress& progress);
void write_status_file(const std::filesystem::path& path, const ExperimentProgress& progress);
// std::runtime_error naming the file when it is missing or not a status file.
ExperimentProgress read_status_file(const std::filesystem::path& path);

}  // namespace benthic
