#include "jobs/console_progress.hpp"

#include <cstdio>
#include <string>

namespace benthic {

ConsoleProgress::ConsoleProgress(std::ostream& out, const std::vector<Run>& runs, int generations)
    : out_(out), runs_(runs.size()), generations_(generations) {
  for (const Run& run : runs) {
    if (run.finished()) ++runs_done_;
    if (run.generation() < generations)
      generations_total_ += static_cast<std::size_t>(generations - run.generation());
  }
}

std::string ConsoleProgress::format_line(const Run& run, const GenerationStats& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "run %-14s gen %4d  best %8.3f  median %8.3f  q1 %8.3f  q3 %8.3f  archive %5zu  "
                "simulated %4zu  failed %zu",
                run.spec().name().c_str(), s.generation, s.best, s.median, s.q1, s.q3,
                s.archive_size, s.evaluated, s.failed);
  return line;
}

std::string ConsoleProgress::overall_line() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(evaluations_) / elapsed : 0.0;
  // Generations take about as long as the ones done so far.
  const double left =
      generations_done_ == 0
          ? 0.0
          : elapsed / static_cast<double>(generations_done_) *
                static_cast<double>(generations_total_ -
                                    std::min(generations_done_, generations_total_));
  char line[256];
  std::snprintf(line, sizeof line,
                "== %zu/%zu runs done, %zu/%zu generations, %.1f evaluations/s, %.0f s elapsed, "
                "about %.0f s left",
                runs_done_, runs_, generations_done_, generations_total_, rate, elapsed, left);
  return line;
}

void ConsoleProgress::generation_scored(const Run& run, const GenerationStats& stats) {
  ++generations_done_;
  evaluations_ += stats.evaluated;
  out_ << format_line(run, stats) << '\n';
  // A round: as many generations as runs. A finishing run prints its own overall line.
  const bool round_done = runs_ > 0 && generations_done_ % runs_ == 0;
  const bool last_of_run = run.generation() + 1 >= generations_;
  if (round_done && !last_of_run) out_ << overall_line() << '\n';
  out_ << std::flush;
}

void ConsoleProgress::run_advanced(const Run& run) {
  if (!run.finished()) return;
  ++runs_done_;
  out_ << "== run " << run.spec().name() << " finished\n" << overall_line() << std::endl;
}

}  // namespace benthic
