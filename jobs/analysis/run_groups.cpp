#include "jobs/analysis/run_groups.hpp"

#include <algorithm>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace benthic {
namespace {

namespace fs = std::filesystem;

std::string joined(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : separator) + item;
  return text;
}

bool same_path(const fs::path& a, const fs::path& b) {
  if (a.empty() || b.empty()) return false;
  std::error_code error;
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}

// The label of a run's experiment: --label for its input or experiment directory, else the
// experiment's name.
std::string experiment_label(const StoredRun& run, const GroupingOptions& options,
                             std::vector<bool>& used) {
  for (std::size_t i = 0; i < options.labels.size(); ++i) {
    const fs::path where = options.labels[i].first;
    if (same_path(where, run.input) || same_path(where, run.experiment_directory) ||
        same_path(where, run.file)) {
      used[i] = true;
      return options.labels[i].second;
    }
  }
  return run.experiment;
}

// "evolution.mutation_rate" -> "mutation_rate"
std::string short_key(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// "world.duration (15 in a/runs/nm0-1.h5, 12 in b/runs/nm0-1.h5)": one example of each value.
std::string describe(const std::string& key, const std::vector<const StoredRun*>& runs) {
  std::map<std::string, std::string> example;
  for (const StoredRun* r : runs) {
    const auto found = r->keys.find(key);
    const std::string value = key == "condition"       ? r->condition
                              : found == r->keys.end() ? "(absent)"
                                                       : found->second;
    example.emplace(value, r->file.string());
  }
  std::vector<std::string> parts;
  for (const auto& [value, file] : example) {
    if (parts.size() == 3) {
      parts.push_back("...");
      break;
    }
    parts.push_back(value + " in " + file);
  }
  return key + " (" + joined(parts) + ")";
}

}  // namespace

std::pair<std::string, std::string> parse_label(const std::string& text) {
  const auto equals = text.rfind('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw std::invalid_argument("'" + text + "' is not DIR=NAME");
  return {text.substr(0, equals), text.substr(equals + 1)};
}

Grouping group_runs(const std::vector<StoredRun>& runs, const GroupingOptions& options) {
  Grouping grouping;
  const bool by_keys = !options.group_by.empty();
  grouping.keys = by_keys ? options.group_by : std::vector<std::string>{"experiment", "condition"};
  std::vector<bool> label_used(options.labels.size(), false);

  // Each run's values of the grouping keys.
  std::vector<std::vector<std::pair<std::string, std::string>>> values(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (const std::string& key : grouping.keys)
      values[i].emplace_back(key, key == "experiment"
                                      ? experiment_label(runs[i], options, label_used)
                                      : key_value(runs[i], key));
  for (std::size_t i = 0; i < options.labels.size(); ++i)
    if (!label_used[i])
      throw std::runtime_error("--label " + options.labels[i].first + "=" +
                               options.labels[i].second + ": no run was read from " +
                               options.labels[i].first);

  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto found = std::find_if(grouping.groups.begin(), grouping.groups.end(),
                              [&](const RunGroup& g) { return g.values == values[i]; });
    if (found == grouping.groups.end()) {
      grouping.groups.push_back({"", values[i], {}});
      found = grouping.groups.end() - 1;
    }
    found->members.push_back(i);
  }
  for (RunGroup& g : grouping.groups)
    std::stable_sort(g.members.begin(), g.members.end(),
                     [&](std::size_t a, std::size_t b) { return runs[a].seed < runs[b].seed; });

  // Labels: only the values that differ between groups (one experiment: the conditions).
  std::vector<bool> varies(grouping.keys.size(), false);
  for (std::size_t k = 0; k < grouping.keys.size(); ++k)
    for (const RunGroup& g : grouping.groups)
      varies[k] = varies[k] || g.values[k].second != grouping.groups.front().values[k].second;
  for (RunGroup& g : grouping.groups) {
    std::vector<std::string> parts;
    for (std::size_t k = 0; k < grouping.keys.size(); ++k) {
      // A key all groups share says nothing; one group of one experiment is its condition.
      const bool only_group = grouping.groups.size() == 1;
      if (!varies[k] && (!only_group || (!by_keys && grouping.keys[k] == "experiment"))) continue;
      const std::string& key = grouping.keys[k];
      const std::string& value = g.values[k].second;
      parts.push_back(key == "experiment" || key == "condition" ? value
                                                                : short_key(key) + "=" + value);
    }
    g.label = parts.empty() ? g.values.back().second : joined(parts, "/");
  }

  // What must not differ.
  std::vector<std::string> problems;
  std::vector<const StoredRun*> all;
  for (const StoredRun& r : runs) all.push_back(&r);
  if (by_keys) {
    std::vector<std::string> outside;
    for (const std::string& key : differing_keys(all))
      if (std::find(options.group_by.begin(), options.group_by.end(), key) ==
          options.group_by.end())
        outside.push_back(describe(key, all));
    if (!outside.empty())
      problems.push_back("the runs differ in keys that are not grouped by: " +
                         joined(outside, "; "));
  }
  for (const RunGroup& g : grouping.groups) {
    std::vector<const StoredRun*> members;
    for (std::size_t i : g.members) members.push_back(&runs[i]);
    std::vector<std::string> keys = differing_keys(members);
    std::set<std::string> conditions;
    for (const StoredRun* r : members) conditions.insert(r->condition);
    if (conditions.size() > 1) keys.insert(keys.begin(), "condition");
    std::vector<std::string> described;
    for (const std::string& key : keys)
      if (!by_keys || std::find(options.group_by.begin(), options.group_by.end(), key) ==
                          options.group_by.end())
        described.push_back(describe(key, members));
    if (!described.empty())
      problems.push_back("group '" + g.label + "' mixes runs that differ in " +
                         joined(described, "; "));
    std::map<std::uint64_t, std::string> seen;
    for (const StoredRun* r : members) {
      const auto [it, fresh] = seen.emplace(r->seed, r->file.string());
      if (!fresh)
        problems.push_back("group '" + g.label + "' holds seed " + std::to_string(r->seed) +
                           " twice (" + it->second + ", " + r->file.string() +
                           "): the same run counted twice is not an independent sample");
    }
  }
  if (!problems.empty()) {
    std::string message = joined(problems, "\n  ");
    if (!options.allow_differences)
      throw std::runtime_error(
          "the runs cannot be compared as grouped:\n  " + message +
          "\nGroup by the differing keys (--group-by KEY[,KEY]), give the experiments their own "
          "names (--label DIR=NAME), or pool them anyway (--allow-differences).");
    for (const std::string& p : problems) grouping.warnings.push_back(p + " (allowed)");
  }

  // What differs between groups: the comparison's subject.
  grouping.between = differing_keys(all);
  std::vector<std::string> few;
  for (const RunGroup& g : grouping.groups)
    if (g.members.size() < kFewRuns)
      few.push_back("'" + g.label + "' " + std::to_string(g.members.size()));
  if (!few.empty())
    grouping.warnings.push_back(
        "few runs (group " + joined(few) + "): with fewer than " + std::to_string(kFewRuns) +
        " runs per group the tests have little power; a difference they miss may still be real");
  return grouping;
}

}  // namespace benthic
