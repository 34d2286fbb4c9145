#include "jobs/monitor/experiment_monitor.hpp"

#include "io/h5/store_error.hpp"

namespace benthic {
namespace {

// The statistics rows of every run's file (a resumed run's generations before this session).
std::vector<std::vector<StatisticsRow>> stored_rows(const ExperimentLayout& layout,
                                                    const ExperimentRecord& record) {
  std::vector<std::vector<StatisticsRow>> rows;
  for (const RunEntry& entry : record.runs) {
    const MirroredRunFile copies(layout.directory / entry.file);
    try {
      rows.push_back(RunFile::open(copies.readable_copy(), h5::Access::read_only).statistics());
    } catch (const StoreError&) {
      rows.emplace_back();  // a new run file being made: nothing to learn from yet
    }
  }
  return rows;
}

std::size_t unfinished(const std::vector<Run>& runs) {
  std::size_t count = 0;
  for (const Run& run : runs) count += run.finished() ? 0 : 1;
  return count;
}

}  // namespace

ExperimentMonitor::ExperimentMonitor(const ExperimentLayout& layout, const ExperimentRecord& record,
                                     const std::vector<Run>& runs, SessionStart start,
                                     int processes)
    : status_file_(layout.status_file()),
      events_(layout.events_file()),
      tracker_(record.name, record.generations, runs, stored_rows(layout, record),
               ProgressTracker::Clock::now()) {
  events_.append(start == SessionStart::started ? "start" : "resume",
                 {{"experiment", record.name},
                  {"runs", runs.size()},
                  {"runs_to_continue", unfinished(runs)},
                  {"generations", record.generations},
                  {"processes", processes}});
  write_status();
}

void ExperimentMonitor::generation_scored(const Run& run, const GenerationStats& stats) {
  const double wall = tracker_.generation_scored(run, stats, ProgressTracker::Clock::now());
  events_.append("generation", generation_fields(run.spec().name(), stats, wall));
}

void ExperimentMonitor::run_advanced(const Run& run) {
  tracker_.run_advanced(run);
  if (run.finished())
    events_.append("run_finished", {{"run", run.spec().name()}, {"generations", run.generation()}});
  write_status();
}

void ExperimentMonitor::close(bool all_finished, int signal) {
  if (!all_finished) tracker_.stop();
  state_ = all_finished ? "finished" : "stopped";
  const ExperimentProgress p = progress();
  nlohmann::ordered_json fields{{"runs_done", p.runs_done},
                                {"generations_done", p.generations_done},
                                {"elapsed_seconds", p.figures.elapsed_seconds}};
  if (!all_finished) fields["signal"] = signal;
  events_.append(all_finished ? "finish" : "stop", fields);
  write_status();
}

void ExperimentMonitor::failed(const std::string& message) {
  state_ = "failed";
  events_.append("failure", {{"message", message}});
  write_status();
}

ExperimentProgress ExperimentMonitor::progress() const {
  return tracker_.progress(state_, ProgressTracker::Clock::now());
}

void ExperimentMonitor::write_status() const {
  write_status_file(status_file_, progress());
}

void write_stored_status(const ExperimentLayout& layout, const ExperimentRecord& record,
                         const std::vector<Run>& runs, const std::string& state) {
  const auto now = ProgressTracker::Clock::now();
  const ProgressTracker stored(record.name, record.generations, runs, stored_rows(layout, record),
                               now);
  write_status_file(layout.status_file(), stored.progress(state, now));
}

}  // namespace benthic
