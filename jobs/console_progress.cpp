#include "jobs/console_progress.hpp"

#include <cstdio>
#include <string>

namespace benthic {

ConsoleProgress::ConsoleProgress(std::ostream& out, std::size_t runs, int generations)
    : out_(out), runs_(runs), generations_(generations) {}

std::string ConsoleProgress::format_line(const Run& run, const GenerationStats& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "run %-14s gen %4d  best %8.3f  median %8.3f  q1 %8.3f  q3 %8.3f  archive %5zu  "
                "simulated %4zu  failed %zu",
                run.spec().name().c_str(), s.generation, s.best, s.median, s.q1, s.q3,
                s.archive_size, s.evaluated, s.failed);
  return line;
}

void ConsoleProgress::generation_scored(const Run& run, const GenerationStats& stats) {
  ++generations_done_;
  evaluations_ += stats.evaluated;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(evaluations_) / elapsed : 0.0;
  const double total = static_cast<double>(runs_) * generations_;
  const double left = total - static_cast<double>(generations_done_);
  const double per_generation = elapsed / static_cast<double>(generations_done_);
  char tail[128];
  std::snprintf(tail, sizeof tail, "  |  %.1f eval/s  ETA %.0f s", rate, left * per_generation);
  out_ << format_line(run, stats) << tail << '\n';
}

void ConsoleProgress::run_advanced(const Run& run) {
  if (!run.finished()) return;
  ++runs_done_;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  out_ << "== run " << run.spec().name() << " finished (" << runs_done_ << "/" << runs_
       << " runs done, " << static_cast<long>(elapsed) << " s elapsed)" << std::endl;
}

}  // namespace benthic
