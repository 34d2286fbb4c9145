// What a running experiment has done and how long the rest will take, per run and overall: the
// figures status.json, the console's overall line and `benthic watch` show. Fed by the driver's
// events (through ExperimentMonitor) with the time they happened, so that tests can drive it
// with a clock of their own.
//
// The time left is learnt from the evaluation seconds seen (time_left.hpp): a run's is the
// predicted evaluation seconds of its remaining generations times the wall seconds its
// generations took per evaluation second so far (which holds its share of the workers and the
// master's overhead); the experiment's is the larger of the longest run's and every run's
// predicted evaluation seconds over the rate at which this session got through them.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "evo/run.hpp"
#include "io/store/run_file.hpp"
#include "jobs/monitor/status_file.hpp"
#include "jobs/monitor/time_left.hpp"

namespace benthic {

class ProgressTracker {
 public:
  using Clock = std::chrono::steady_clock;

  // `runs` as the driver starts them; `history[i]` the statistics rows run i's file already
  // holds (empty for a new experiment): they give the best so far and the cost trend at once.
  ProgressTracker(std::string experiment, int generations, const std::vector<Run>& runs,
                  const std::vector<std::vector<StatisticsRow>>& history, Clock::time_point start);

  // Returns the generation's wall time: since the run's previous generation (or the start).
  double generation_scored(const Run& run, const GenerationStats& stats, Clock::time_point now);
  void run_advanced(const Run& run);
  // The runs not finished are marked stopped.
  void stop();

  ExperimentProgress progress(const std::string& state, Clock::time_point now) const;

 private:
  struct RunTrack {
    RunProgressEntry shown;
    GenerationCostTrend trend;
    double evaluation_seconds = 0;  // of every generation seen, stored ones included
    double wall_seconds = 0;
    int generations_seen = 0;
    double session_evaluation_seconds = 0;
    Clock::time_point last;                  // its previous generation (or the start)
    std::optional<Clock::time_point> ended;  // when it finished in this session
  };
  std::optional<double> run_seconds_left(const RunTrack& track) const;

  std::string experiment_;
  int generations_;
  Clock::time_point start_;
  std::vector<RunTrack> runs_;
};

}  // namespace benthic
