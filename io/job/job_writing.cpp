// Writing a resolved job out: every parameter as TOML (each line's origin as a comment when
// known) or as JSON (the values, and their origins in the same shape). The reading is
// job_file.cpp; both are declared in job_file.hpp.
#include "io/job/job_file.hpp"

#include <algorithm>
#include <sstream>

#include <toml.hpp>

#include "io/job/job_param_walk.hpp"
#include "io/job/job_value.hpp"

namespace benthic {
namespace {

struct JobRow {
  std::string section;  // "" for the top-level preset
  std::string key;
  std::string dotted;  // "section.key", or "preset"
  toml::value value;
};

std::vector<JobRow> job_rows(const JobParams& params) {
  std::vector<JobRow> rows{{"", "preset", "preset", encode(params.preset)}};
  JobParams copy = params;  // the visitor is not const
  for_each_param(copy, [&](const std::string& section, const ParamInfo& info, auto& field) {
    const std::string key(info.key);
    rows.push_back({section, key, section + "." + key, encode(field)});
  });
  return rows;
}

// One line per key, its origin as a comment aligned within its section.
std::string toml_lines(const std::vector<JobRow>& rows, const Origins* origins) {
  std::string text;
  for (std::size_t first = 0; first < rows.size();) {
    std::size_t last = first;
    while (last < rows.size() && rows[last].section == rows[first].section) ++last;
    std::size_t key_width = 0, line_width = 0;
    std::vector<std::string> values;
    for (std::size_t i = first; i < last; ++i) key_width = std::max(key_width, rows[i].key.size());
    for (std::size_t i = first; i < last; ++i) {
      values.push_back(toml_text(rows[i].value));
      line_width = std::max(line_width, key_width + 3 + values.back().size());
    }
    if (!rows[first].section.empty()) text += "\n[" + rows[first].section + "]\n";
    for (std::size_t i = first; i < last; ++i) {
      std::string line = rows[i].key;
      line.resize(key_width, ' ');
      line += " = " + values[i - first];
      if (origins) {
        line.resize(line_width, ' ');
        line += "  # " + std::string(enum_name(origins->at(rows[i].dotted)));
      }
      text += line + "\n";
    }
    first = last;
  }
  return text;
}

nlohmann::ordered_json& json_section(nlohmann::ordered_json& root, const std::string& section) {
  nlohmann::ordered_json* node = &root;
  std::istringstream parts(section);
  for (std::string part; std::getline(parts, part, '.');) node = &(*node)[part];
  return *node;
}

}  // namespace

std::string job_to_toml(const JobParams& params) {
  return "# A benthic job with every parameter resolved.\n" + toml_lines(job_rows(params), nullptr);
}

std::string job_to_toml(const ResolvedJob& job) {
  return "# " + job.source +
         " with every parameter resolved. After each value, where it came from:\n"
         "# preset (the preset's default), file (the job file) or command line (--set).\n" +
         toml_lines(job_rows(job.params), &job.origins);
}

nlohmann::ordered_json job_to_json_value(const JobParams& params) {
  nlohmann::ordered_json root = nlohmann::ordered_json::object();
  root[kModelRevisionKey] = params.model_revision;
  for (const auto& row : job_rows(params))
    json_section(root, row.section)[row.key] = to_json(row.value);
  return root;
}

std::string job_to_json(const JobParams& params) {
  return job_to_json_value(params).dump(2);
}

nlohmann::ordered_json job_to_json_value(const ResolvedJob& job) {
  nlohmann::ordered_json origins = nlohmann::ordered_json::object();
  for (const auto& row : job_rows(job.params))
    json_section(origins, row.section)[row.key] =
        std::string(enum_name(job.origins.at(row.dotted)));
  return {{"job", job_to_json_value(job.params)}, {"origins", origins}};
}

}  // namespace benthic
