#include "jobs/store/job_differences.hpp"

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "io/job/job_file.hpp"

namespace benthic {
namespace {

// "section.key" -> value text, for every leaf of a job's JSON.
void flatten(const nlohmann::ordered_json& value, const std::string& prefix,
             std::map<std::string, std::string>& leaves) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items())
      flatten(child, prefix.empty() ? key : prefix + "." + key, leaves);
    return;
  }
  leaves[prefix] = value.dump();
}

}  // namespace

std::vector<std::string> job_differences(const JobParams& before, const JobParams& after) {
  std::map<std::string, std::string> a, b;
  flatten(job_to_json_value(before), "", a);
  flatten(job_to_json_value(after), "", b);
  std::set<std::string> keys;
  for (const auto& [key, value] : a) keys.insert(key);
  for (const auto& [key, value] : b) keys.insert(key);
  std::vector<std::string> differences;
  for (const std::string& key : keys) {
    const std::string old_value = a.count(key) ? a[key] : "(none)";
    const std::string new_value = b.count(key) ? b[key] : "(none)";
    if (old_value != new_value) differences.push_back(key + ": " + old_value + " -> " + new_value);
  }
  return differences;
}

}  // namespace benthic
