// The command-line options that choose and group stored runs, shared by `compare` and `report`:
// --label DIR=NAME, --group-by, --where and --allow-differences, turned into GroupingOptions.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "jobs/analysis/run_groups.hpp"

namespace benthic {

struct GroupingArguments {
  std::vector<std::string> labels;  // DIR=NAME
  std::vector<std::string> group_by;
  std::vector<std::string> where;  // KEY=VALUE
  bool allow_differences = false;

  // A malformed --label is a usage error (CLI::ValidationError naming the option).
  GroupingOptions options() const {
    GroupingOptions o;
    for (const std::string& l : labels) {
      try {
        o.labels.push_back(parse_label(l));
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--label", e.what());
      }
    }
    o.group_by = group_by;
    o.allow_differences = allow_differences;
    o.where = where;
    return o;
  }
};

}  // namespace benthic
