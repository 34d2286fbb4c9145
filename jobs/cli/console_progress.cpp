#include "jobs/cli/console_progress.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "jobs/monitor/event_log.hpp"

namespace benthic {
namespace {

// "2026-12-17T21:03:05Z " from the event log's stamp (milliseconds are noise on a console).
std::string stamp() {
  const std::string full = utc_timestamp();
  return full.substr(0, 19) + "Z ";
}

}  // namespace

std::string duration_text(std::optional<double> seconds) {
  if (!seconds || !std::isfinite(*seconds)) return "?";
  const long total = std::lround(std::max(0.0, *seconds));
  char text[64];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld h %02ld min", total / 3600, total % 3600 / 60);
  else if (total >= 60)
    std::snprintf(text, sizeof text, "%ld min %02ld s", total / 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%ld s", total);
  return text;
}

ConsoleProgress::ConsoleProgress(std::ostream& out, const std::vector<Run>& runs,
                                 ConsoleOptions options,
                                 std::function<ExperimentProgress()> progress)
    : out_(out), runs_(runs.size()), options_(options), progress_(std::move(progress)) {}

std::string ConsoleProgress::format_line(const Run& run, const GenerationStats& s) {
  char line[256];
  std::snprintf(line, sizeof line,
                "run %-14s gen %4d  best %8.3f  median %8.3f  q1 %8.3f  q3 %8.3f  archive %5zu  "
                "simulated %4zu  failed %zu",
                run.spec().name().c_str(), s.generation, s.best, s.median, s.q1, s.q3,
                s.archive_size, s.evaluated, s.failed);
  return line;
}

std::string ConsoleProgress::overall_line(const ExperimentProgress& p) {
  char line[256];
  std::snprintf(line, sizeof line,
                "== %zu/%zu runs done, %d/%d generations, %.1f evaluations/s, %s elapsed, "
                "about %s left",
                p.runs_done, p.runs.size(), p.generations_done, p.generations_total,
                p.figures.evaluations_per_second, duration_text(p.figures.elapsed_seconds).c_str(),
                duration_text(p.figures.seconds_left).c_str());
  return line;
}

std::string ConsoleProgress::bar_line(const ExperimentProgress& p) {
  constexpr int width = 30;
  const double done =
      p.generations_total > 0 ? static_cast<double>(p.generations_done) / p.generations_total : 0.0;
  const int filled = static_cast<int>(done * width);
  char line[256];
  std::snprintf(line, sizeof line, "[%s%s] %3.0f%%  %zu/%zu runs  %.1f evaluations/s  %s left",
                std::string(static_cast<std::size_t>(filled), '#').c_str(),
                std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done * 100,
                p.runs_done, p.runs.size(), p.figures.evaluations_per_second,
                duration_text(p.figures.seconds_left).c_str());
  return line;
}

void ConsoleProgress::print(const std::string& line) {
  out_ << stamp() << line << '\n';
}

void ConsoleProgress::draw_bar() {
  const std::string bar = stamp() + bar_line(progress_());
  out_ << '\r' << bar;
  if (bar.size() < bar_width_) out_ << std::string(bar_width_ - bar.size(), ' ');
  bar_width_ = bar.size();
  out_ << std::flush;
}

void ConsoleProgress::generation_scored(const Run& run, const GenerationStats& stats) {
  ++generations_scored_;
  if (options_.style == ProgressStyle::bar) return;  // drawn when the run has advanced
  if (!options_.quiet) print(format_line(run, stats));
  out_ << std::flush;
}

void ConsoleProgress::run_advanced(const Run& run) {
  if (options_.style == ProgressStyle::bar) {
    draw_bar();
    return;
  }
  // A round: as many generations as runs. A finishing run prints its own overall line.
  const bool round_done = runs_ > 0 && generations_scored_ % runs_ == 0;
  if (run.finished()) {
    if (!options_.quiet) print("== run " + run.spec().name() + " finished");
    print(overall_line(progress_()));
  } else if (round_done) {
    print(overall_line(progress_()));
  }
  out_ << std::flush;
}

void ConsoleProgress::close() {
  if (options_.style == ProgressStyle::bar && bar_width_ > 0) out_ << std::endl;
}

}  // namespace benthic
