// The live record of a running experiment for whoever follows it: DIR/events.jsonl (a line per
// generation of each run, per start, resume, run finished, finish, stop and failure) and
// DIR/status.json (the figures of ProgressTracker), rewritten whenever a run advances. Observes
// the driver after the store, so that nothing is announced that is not stored.
#pragma once

#include <string>
#include <vector>

#include "io/store/experiment_file.hpp"
#include "jobs/monitor/event_log.hpp"
#include "jobs/monitor/progress_tracker.hpp"
#include "jobs/store/evolve_and_store.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {

class ExperimentMonitor final : public ExperimentObserver {
 public:
  // Appends the start (or resume) line and writes status.json. Reads the run files in
  // the directory for the generations they already hold (a resumed experiment's best so far and
  // cost trend).
  ExperimentMonitor(const ExperimentLayout& layout, const ExperimentRecord& record,
                    const std::vector<Run>& runs, SessionStart start, int processes);

  void generation_scored(const Run& run, const GenerationStats& stats) override;
  void run_advanced(const Run& run) override;
  // After the driver returned: a finish line, or a stop line naming `signal`.
  void close(bool all_finished, int signal);
  // The driver ended by an exception: a failure line with its message.
  void failed(const std::string& message);

  ExperimentProgress progress() const;

 private:
  void write_status() const;

  std::filesystem::path status_file_;
  EventLog events_;
  ProgressTracker tracker_;
  std::string state_ = "running";
};

// status.json for `runs` as their files hold them (best so far, generations done), with no
// session's figures: what `benthic resume` leaves before it continues, or when it has nothing to
// do.
void write_stored_status(const ExperimentLayout& layout, const ExperimentRecord& record,
                         const std::vector<Run>& runs, const std::string& state);

}  // namespace benthic
