// Progress on the console: one line per scored generation of each run, printed from the same
// GenerationStats row the store writes, and an overall line (runs done, evaluations per second,
// estimated time left) every `overall_every` generations.
#pragma once

#include <chrono>
#include <ostream>

#include "jobs/experiment.hpp"

namespace benthic {

class ConsoleProgress final : public ExperimentObserver {
 public:
  ConsoleProgress(std::ostream& out, std::size_t runs, int generations);
  void generation_scored(const Run& run, const GenerationStats& stats) override;
  void run_advanced(const Run& run) override;

  // The console line of one generation.
  static std::string format_line(const Run& run, const GenerationStats& stats);

 private:
  std::ostream& out_;
  std::size_t runs_;
  int generations_;
  std::size_t runs_done_ = 0;
  std::size_t generations_done_ = 0;
  std::size_t evaluations_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace benthic
