// Progress on the console: one line per scored generation of each run, printed from the same
// GenerationStats row the store writes, and an overall line — runs done, generations done,
// evaluations per second, estimated time left — after every round of generations (one per run)
// and whenever a run finishes.
#pragma once

#include <chrono>
#include <ostream>
#include <vector>

#include "jobs/experiment.hpp"

namespace benthic {

class ConsoleProgress final : public ExperimentObserver {
 public:
  // `runs` as the driver starts them (a resumed run counts only its generations left).
  ConsoleProgress(std::ostream& out, const std::vector<Run>& runs, int generations);
  void generation_scored(const Run& run, const GenerationStats& stats) override;
  void run_advanced(const Run& run) override;

  // The console line of one generation.
  static std::string format_line(const Run& run, const GenerationStats& stats);
  // The overall line.
  std::string overall_line() const;

 private:
  std::ostream& out_;
  std::size_t runs_;
  int generations_;
  std::size_t runs_done_ = 0;
  std::size_t generations_total_ = 0;  // to do in this session
  std::size_t generations_done_ = 0;   // in this session
  std::size_t evaluations_ = 0;        // simulated in this session
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace benthic
