#include "io/job/job_errors.hpp"

namespace benthic {

std::string JobIssue::message() const {
  std::string text = source;
  if (line > 0) text.append(":").append(std::to_string(line));
  text.append(": ");
  if (!key.empty()) text.append(key).append(": ");
  return text.append(reason);
}

namespace {

std::string summary(const std::string& job, const std::vector<JobIssue>& issues) {
  std::string text =
      job + ": " + std::to_string(issues.size()) + (issues.size() == 1 ? " error" : " errors");
  for (const auto& issue : issues) text += "\n  " + issue.message();
  return text;
}

}  // namespace

JobFileError::JobFileError(const std::string& job, std::vector<JobIssue> issues)
    : std::runtime_error(summary(job, issues)), issues_(std::move(issues)) {}

}  // namespace benthic
