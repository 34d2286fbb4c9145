#include "jobs/monitor/progress_tracker.hpp"

#include <algorithm>

namespace benthic {
namespace {

void note_best(RunProgressEntry& shown, const GenerationStats& stats) {
  if (!shown.best_so_far || stats.best > *shown.best_so_far) {
    shown.best_so_far = stats.best;
    shown.best_generation = stats.generation;
  }
}

double seconds_between(ProgressTracker::Clock::time_point from,
                       ProgressTracker::Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

ProgressTracker::ProgressTracker(std::string experiment, int generations,
                                 const std::vector<Run>& runs,
                                 const std::vector<std::vector<StatisticsRow>>& history,
                                 Clock::time_point start)
    : experiment_(std::move(experiment)), generations_(generations), start_(start) {
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& run = runs[i];
    RunTrack track;
    track.shown.name = run.spec().name();
    track.shown.condition = run.spec().condition;
    track.shown.seed = run.spec().seed;
    track.shown.status = run.finished() ? "finished" : "running";
    track.shown.generations_done = run.generation();
    track.last = start;
    if (i < history.size())
      for (const StatisticsRow& row : history[i]) {
        if (row.stats.generation >= run.generation()) break;  // beyond the checkpoint
        note_best(track.shown, row.stats);
        track.trend.add(row.stats.generation, row.stats.evaluation_seconds);
        track.evaluation_seconds += row.stats.evaluation_seconds;
        track.wall_seconds += row.wall_seconds;
        ++track.generations_seen;
      }
    runs_.push_back(std::move(track));
  }
}

double ProgressTracker::generation_scored(const Run& run, const GenerationStats& stats,
                                          Clock::time_point now) {
  RunTrack& track = runs_.at(run.spec().index);
  const double wall = seconds_between(track.last, now);
  track.last = now;
  note_best(track.shown, stats);
  track.trend.add(stats.generation, stats.evaluation_seconds);
  track.evaluation_seconds += stats.evaluation_seconds;
  track.wall_seconds += wall;
  ++track.generations_seen;
  track.session_evaluation_seconds += stats.evaluation_seconds;
  track.shown.figures.evaluations += stats.evaluated;
  return wall;
}

void ProgressTracker::run_advanced(const Run& run) {
  RunTrack& track = runs_.at(run.spec().index);
  track.shown.generations_done = run.generation();
  if (run.finished() && track.shown.status != "finished") {
    track.shown.status = "finished";
    track.ended = track.last;
  }
}

void ProgressTracker::stop() {
  for (RunTrack& track : runs_)
    if (track.shown.status != "finished") track.shown.status = "stopped";
}

std::optional<double> ProgressTracker::run_seconds_left(const RunTrack& track) const {
  if (track.shown.status == "finished") return 0.0;
  if (track.generations_seen == 0) return std::nullopt;
  const int from = track.shown.generations_done;
  if (track.evaluation_seconds > 0)
    return track.trend.predicted(from, generations_) * track.wall_seconds /
           track.evaluation_seconds;
  // Nothing was simulated for long enough to time: the mean generation's wall time.
  return (generations_ - from) * track.wall_seconds / track.generations_seen;
}

ExperimentProgress ProgressTracker::progress(const std::string& state,
                                             Clock::time_point now) const {
  ExperimentProgress p;
  p.experiment = experiment_;
  p.state = state;
  p.generations = generations_;
  p.figures.elapsed_seconds = seconds_between(start_, now);
  double predicted = 0, session_evaluation_seconds = 0, longest = 0;
  bool known = true;
  for (const RunTrack& track : runs_) {
    RunProgressEntry run = track.shown;
    run.figures.elapsed_seconds = seconds_between(start_, track.ended.value_or(now));
    run.figures.evaluations_per_second =
        run.figures.elapsed_seconds > 0
            ? static_cast<double>(run.figures.evaluations) / run.figures.elapsed_seconds
            : 0.0;
    run.figures.seconds_left = run_seconds_left(track);
    if (run.status == "finished") ++p.runs_done;
    if (!run.figures.seconds_left) known = false;
    longest = std::max(longest, run.figures.seconds_left.value_or(0.0));
    if (run.status != "finished")
      predicted += track.trend.predicted(run.generations_done, generations_);
    session_evaluation_seconds += track.session_evaluation_seconds;
    p.generations_done += run.generations_done;
    p.generations_total += generations_;
    p.figures.evaluations += run.figures.evaluations;
    p.runs.push_back(std::move(run));
  }
  const double elapsed = p.figures.elapsed_seconds;
  p.figures.evaluations_per_second =
      elapsed > 0 ? static_cast<double>(p.figures.evaluations) / elapsed : 0.0;
  if (known) {
    // This session's rate of evaluation seconds per wall second: every worker's share.
    const double overall =
        session_evaluation_seconds > 0 ? predicted * elapsed / session_evaluation_seconds : 0.0;
    p.figures.seconds_left = std::max(longest, overall);
  }
  return p;
}

}  // namespace benthic
