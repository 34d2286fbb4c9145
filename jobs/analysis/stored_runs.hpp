// The stored runs that `benthic compare`, `export` and `report` read: every run file of the
// experiment directories (and run files) given on the command line, with its identity (the
// experiment, its directory, condition, seed) and its resolved job flattened into keys
// ("evolution.mutation_rate" -> "0.75"), the keys runs are grouped and checked by.
//
// An input is a run file, an experiment directory (DIR/runs/*.h5), or a directory of experiment
// directories (an array job's DIR/task-*: every subdirectory holding runs/, in name order).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace benthic {

struct StoredRun {
  std::filesystem::path file;                  // the run file (runs/<condition>-<seed>.h5)
  std::filesystem::path input;                 // the command-line input it was found through
  std::filesystem::path experiment_directory;  // the directory holding runs/ ("" for a bare file)
  std::string experiment;                      // experiment.name
  std::string condition;
  std::uint64_t seed = 0;
  std::uint64_t index = 0;  // its position in its experiment
  std::size_t descriptor_dimension = 0;
  int generations_done = 0;
  std::string job_json;
  // Every key of the resolved job, flattened, to its value as text (strings without quotes,
  // arrays as JSON): "world.duration" -> "15", "preset" -> "paper".
  std::map<std::string, std::string> keys;

  std::string name() const { return condition + "-" + std::to_string(seed); }
};

// The run files of the inputs, each experiment's runs in the job's order, inputs in the order
// given. Throws std::runtime_error naming the path when an input is missing, holds no run file,
// or a run file is damaged or not a run (StoreError).
std::vector<std::filesystem::path> expand_run_inputs(
    const std::vector<std::filesystem::path>& inputs);

// Reads the headers of every run of `inputs` (not the generations).
std::vector<StoredRun> load_stored_runs(const std::vector<std::filesystem::path>& inputs);

// Keys that describe which runs an experiment holds or where it writes, not the runs' model:
// experiment.* (name, conditions, runs, seeds), output.*, evolution.generations (runs are
// compared at generations they all reached) and guards.wall_seconds (a machine's budget).
bool is_bookkeeping_key(const std::string& key);

// The keys (not bookkeeping) whose values differ between some of `runs`, in name order.
std::vector<std::string> differing_keys(const std::vector<const StoredRun*>& runs);

// The value of `key` for a run; the run's pseudo-keys `experiment`, `condition`, `seed` and
// `directory` too. Throws std::runtime_error for an unknown key (with the closest known ones).
std::string key_value(const StoredRun& run, const std::string& key);

// The runs whose value of every KEY equals VALUE, for each "KEY=VALUE" of `conditions` (keys as
// key_value takes them: `condition=nm0`, `evolution.mutation_rate=0.5`; numbers compare by
// value, so 0.50 matches 0.5). Throws std::runtime_error for a malformed condition or an unknown
// key, and when no run is left.
std::vector<StoredRun> select_runs(std::vector<StoredRun> runs,
                                   const std::vector<std::string>& conditions);

// A double as the shortest text that reads back to the same bits ("0.1", "41.66666666666667").
std::string exact_number(double value);

}  // namespace benthic
