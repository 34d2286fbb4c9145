#include "jobs/monitor/progress_table.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "io/store/experiment_file.hpp"
#include "jobs/cli/console_progress.hpp"

namespace benthic {
namespace {

bool holds_experiment(const std::filesystem::path& directory) {
  std::error_code error;
  return std::filesystem::exists(directory / "experiment.h5", error);
}

// Whether a live process holds the directory's lock (DirectoryLock takes it exclusively). A
// shared lock taken and dropped at once tells; it is held for microseconds, far too short to
// keep a job from starting.
bool locked_by_a_process(const std::filesystem::path& directory) {
  const int fd = ::open((directory / ".benthic.lock").c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0;
  ::close(fd);  // releases the shared lock, if taken
  return held;
}

std::string cell(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::string best_text(const RunProgressEntry& run) {
  if (!run.best_so_far) return "-";
  return cell("%.3f", *run.best_so_far) + " (gen " +
         std::to_string(run.best_generation.value_or(0)) + ")";
}

constexpr const char* kRowFormat = "%-*s %-14s %-9s %6s %-9s %11s %-20s %9s %13s %13s\n";

std::string row(int width, const std::string& directory, const std::string& run,
                const std::string& condition, const std::string& seed, const std::string& status,
                const std::string& generations, const std::string& best, const std::string& rate,
                const std::string& elapsed, const std::string& left) {
  char line[512];
  std::snprintf(line, sizeof line, kRowFormat, width, directory.c_str(), run.c_str(),
                condition.c_str(), seed.c_str(), status.c_str(), generations.c_str(), best.c_str(),
                rate.c_str(), elapsed.c_str(), left.c_str());
  return line;
}

std::string fraction(std::size_t done, std::size_t total) {
  return std::to_string(done) + "/" + std::to_string(total);
}

}  // namespace

std::vector<std::filesystem::path> experiment_directories(
    const std::vector<std::filesystem::path>& paths) {
  std::vector<std::filesystem::path> found;
  for (const std::filesystem::path& path : paths) {
    if (holds_experiment(path)) {
      found.push_back(path);
      continue;
    }
    std::vector<std::filesystem::path> inside;
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
      for (const auto& entry : std::filesystem::directory_iterator(path))
        if (entry.is_directory() && holds_experiment(entry.path())) inside.push_back(entry.path());
    if (inside.empty())
      throw std::runtime_error(path.string() +
                               " holds no experiment (no experiment.h5), nor do the directories "
                               "inside it");
    std::sort(inside.begin(), inside.end());
    found.insert(found.end(), inside.begin(), inside.end());
  }
  return found;
}

DirectoryProgress read_directory_progress(const std::filesystem::path& directory) {
  DirectoryProgress d{directory, {}};
  std::error_code error;
  if (std::filesystem::exists(directory / "status.json", error)) {
    d.progress = read_status_file(directory / "status.json");
  } else {
    const ExperimentRecord record = read_experiment_file(directory / "experiment.h5");
    bool all_done = std::all_of(record.runs.begin(), record.runs.end(),
                                [](const RunEntry& e) { return e.status == RunStatus::finished; });
    d.progress = progress_of_record(record, all_done ? "finished" : "stopped");
  }
  if (d.progress.state == "running" && !locked_by_a_process(directory)) {
    d.progress.state = "killed";
    for (RunProgressEntry& run : d.progress.runs)
      if (run.status == "running") run.status = "killed";
  }
  return d;
}

bool all_ended(const std::vector<DirectoryProgress>& directories) {
  return std::none_of(directories.begin(), directories.end(),
                      [](const DirectoryProgress& d) { return d.progress.state == "running"; });
}

bool all_finished(const std::vector<DirectoryProgress>& directories) {
  return std::all_of(directories.begin(), directories.end(),
                     [](const DirectoryProgress& d) { return d.progress.state == "finished"; });
}

std::string progress_table(const std::vector<DirectoryProgress>& directories) {
  // The directories as they were named, the first column as wide as the longest.
  int width = static_cast<int>(std::string("(N directories)").size());
  for (const DirectoryProgress& d : directories)
    width = std::max(width, static_cast<int>(d.directory.string().size()));
  std::string table = row(width, "directory", "run", "condition", "seed", "status", "generations",
                          "best so far", "evals/s", "elapsed", "left");
  std::size_t runs = 0, runs_done = 0;
  int generations_done = 0, generations_total = 0;
  double rate = 0, elapsed = 0, left = 0;
  bool left_known = true;
  for (const DirectoryProgress& d : directories) {
    const ExperimentProgress& p = d.progress;
    const std::string name = d.directory.string();
    for (const RunProgressEntry& r : p.runs)
      table += row(width, name, r.name, r.condition, std::to_string(r.seed), r.status,
                   fraction(static_cast<std::size_t>(r.generations_done),
                            static_cast<std::size_t>(p.generations)),
                   best_text(r), cell("%.1f", r.figures.evaluations_per_second),
                   duration_text(r.figures.elapsed_seconds),
                   r.status == "running" ? duration_text(r.figures.seconds_left) : "-");
    const bool running = p.state == "running";
    table += row(width, name, "(all)", "", "", p.state,
                 fraction(static_cast<std::size_t>(p.generations_done),
                          static_cast<std::size_t>(p.generations_total)),
                 fraction(p.runs_done, p.runs.size()) + " runs done",
                 cell("%.1f", p.figures.evaluations_per_second),
                 duration_text(p.figures.elapsed_seconds),
                 running ? duration_text(p.figures.seconds_left) : "-");
    runs += p.runs.size();
    runs_done += p.runs_done;
    generations_done += p.generations_done;
    generations_total += p.generations_total;
    rate += p.figures.evaluations_per_second;
    if (running) {
      if (!p.figures.seconds_left) left_known = false;
      left = std::max(left, p.figures.seconds_left.value_or(0.0));
    }
    elapsed = std::max(elapsed, p.figures.elapsed_seconds);
  }
  if (directories.size() > 1)
    table += row(
        width, "(" + std::to_string(directories.size()) + " directories)", "(all)", "", "",
        all_ended(directories) ? (all_finished(directories) ? "finished" : "ended") : "running",
        fraction(static_cast<std::size_t>(generations_done),
                 static_cast<std::size_t>(generations_total)),
        fraction(runs_done, runs) + " runs done", cell("%.1f", rate), duration_text(elapsed),
        all_ended(directories) ? "-"
                               : duration_text(left_known ? std::optional(left) : std::nullopt));
  return table;
}

}  // namespace benthic
