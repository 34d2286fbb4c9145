// The progress of many experiment directories (an array job's task directories) as one table,
// one row per run, for `benthic info DIR DIR...` and `benthic watch`. Read from each directory's
// status.json (from experiment.h5 when it has none), so that reading is cheap enough to repeat
// every few seconds while the jobs write.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "jobs/monitor/status_file.hpp"

namespace benthic {

struct DirectoryProgress {
  std::filesystem::path directory;
  ExperimentProgress progress;
};

// The experiment directories `paths` name: each that holds experiment.h5, and for one that does
// not, the directories inside it that do (results/array -> results/array/task-*), sorted.
// std::runtime_error naming a path that holds no experiment.
std::vector<std::filesystem::path> experiment_directories(
    const std::vector<std::filesystem::path>& paths);

// `directory`'s progress. A state `running` in a directory that no process holds (its
// .benthic.lock is free) becomes `killed`: the job died without closing it.
DirectoryProgress read_directory_progress(const std::filesystem::path& directory);

// True when no directory is running any more.
bool all_ended(const std::vector<DirectoryProgress>& directories);
// True when every run of every directory finished.
bool all_finished(const std::vector<DirectoryProgress>& directories);

// The table: a header, a row per run (directory, run, condition, seed, status, generations,
// best so far and its generation, evaluations per second, elapsed, time left), then a line per
// directory and, for several, one for all of them together.
std::string progress_table(const std::vector<DirectoryProgress>& directories);

}  // namespace benthic
