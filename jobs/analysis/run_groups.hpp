// How `benthic compare` (and `export`, `report`) forms groups of runs: by default one group per
// (experiment, condition), labelled by the experiment's name (or --label DIR=NAME); with
// --group-by KEY[,KEY] one group per combination of values of those resolved job keys (and the
// pseudo-keys experiment, condition, seed). Runs of one group must not differ in any model key
// (io: every key but the bookkeeping ones, see is_bookkeeping_key), nor hold one seed twice; with
// --group-by, no run may differ from another in a key that is not grouped by. Otherwise the
// grouping is refused, naming the keys and the files, unless differences are allowed.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "jobs/analysis/stored_runs.hpp"

namespace benthic {

struct GroupingOptions {
  // An input (as given on the command line, or its experiment directory) -> its label.
  std::vector<std::pair<std::string, std::string>> labels;
  std::vector<std::string> group_by;  // empty: experiment, condition
  bool allow_differences = false;
  std::vector<std::string> where;  // KEY=VALUE: only these runs (select_runs)
};

struct RunGroup {
  std::string label;
  std::vector<std::pair<std::string, std::string>> values;  // grouping key -> this group's value
  std::vector<std::size_t> members;                         // indices of runs, by seed
};

struct Grouping {
  std::vector<std::string> keys;  // "experiment", "condition", or the --group-by keys
  std::vector<RunGroup> groups;   // in the order their first run was given
  // Model keys whose values differ between groups (what the comparison is about).
  std::vector<std::string> between;
  std::vector<std::string> warnings;  // differences allowed, few runs
};

// Throws std::runtime_error when the runs cannot be grouped as asked (see above).
Grouping group_runs(const std::vector<StoredRun>& runs, const GroupingOptions& options);

// Parses "DIR=NAME" (std::invalid_argument when it is not of that form).
std::pair<std::string, std::string> parse_label(const std::string& text);

// Below this many runs a group's tests have little power: the report says so.
inline constexpr std::size_t kFewRuns = 5;

}  // namespace benthic
