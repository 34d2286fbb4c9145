// Progress on the console, each line stamped with the UTC time. --progress=lines (the default):
// one line per scored generation of each run, printed from the same GenerationStats row the
// store writes, and an overall line — runs done, generations done, evaluations per second,
// elapsed, estimated time left (ProgressTracker's figures, as status.json holds them) — after
// every round of generations (one per run) and whenever a run finishes. --quiet: the overall
// lines only. --progress=bar: one bar rewritten in place (a carriage return), ended by a newline
// when the job ends.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "jobs/cli/console_options.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/monitor/status_file.hpp"

namespace benthic {

class ConsoleProgress final : public ExperimentObserver {
 public:
  // `runs` as the driver starts them; `progress` gives the figures at the moment it is called.
  ConsoleProgress(std::ostream& out, const std::vector<Run>& runs, ConsoleOptions options,
                  std::function<ExperimentProgress()> progress);
  void generation_scored(const Run& run, const GenerationStats& stats) override;
  void run_advanced(const Run& run) override;
  // Ends the bar's line.
  void close();

  // The console line of one generation (without its time stamp).
  static std::string format_line(const Run& run, const GenerationStats& stats);
  // The overall line (without its time stamp).
  static std::string overall_line(const ExperimentProgress& progress);
  // The bar (without its time stamp).
  static std::string bar_line(const ExperimentProgress& progress);

 private:
  void print(const std::string& line);
  void draw_bar();

  std::ostream& out_;
  std::size_t runs_;
  ConsoleOptions options_;
  std::function<ExperimentProgress()> progress_;
  std::size_t generations_scored_ = 0;  // in this session
  std::size_t bar_width_ = 0;           // of the bar last drawn, to blank what it leaves
};

// "3 h 05 min", "12 min 04 s", "45 s"; "?" when unknown.
std::string duration_text(std::optional<double> seconds);

}  // namespace benthic
