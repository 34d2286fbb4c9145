// The errors of reading a job: every problem found in a job file, its --set overrides and the
// cross-field checks, gathered so that a user fixes them all in one go.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace benthic {

// One problem, with where it is: "jobs/x.toml:12: evolution.populaton: unknown key; ...".
struct JobIssue {
  std::string source;  // the job file's path, "command line" for --set, "JSON" for stored jobs
  int line = 0;        // 0 when unknown (command line, JSON, cross-field checks)
  std::string key;     // "section.key", a section name, or "" for a whole-job problem
  std::string reason;

  std::string message() const;
};

// Thrown when a job has at least one issue; what() lists them all, one per line.
class JobFileError : public std::runtime_error {
 public:
  JobFileError(const std::string& job, std::vector<JobIssue> issues);
  const std::vector<JobIssue>& issues() const { return issues_; }

 private:
  std::vector<JobIssue> issues_;
};

}  // namespace benthic
