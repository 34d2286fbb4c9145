#include "jobs/monitor/event_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <utility>

#include "io/h5/store_error.hpp"

namespace benthic {

EventLog::EventLog(std::filesystem::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw StoreError(path_, "", std::string("cannot open it: ") + std::strerror(errno));
}

EventLog::~EventLog() {
  if (fd_ >= 0) ::close(fd_);
}

EventLog::EventLog(EventLog&& other) noexcept
    : path_(std::move(other.path_)), fd_(std::exchange(other.fd_, -1)) {}

void EventLog::append(const std::string& event, const nlohmann::ordered_json& fields) {
  nlohmann::ordered_json line{{"time", utc_timestamp()}, {"event", event}};
  for (const auto& [key, value] : fields.items()) line[key] = value;
  const std::string text = line.dump() + "\n";
  // One write per line: O_APPEND puts it at the end whole, and nothing waits in a buffer.
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw StoreError(path_, "", std::string("appending a line: ") + std::strerror(errno));
    written += static_cast<std::size_t>(n);
  }
}

nlohmann::ordered_json generation_fields(const std::string& run, const GenerationStats& s,
                                         double wall_seconds) {
  return {{"run", run},
          {"generation", s.generation},
          {"best", s.best},
          {"q1", s.q1},
          {"median", s.median},
          {"q3", s.q3},
          {"archive_size", s.archive_size},
          {"evaluations", s.evaluated},
          {"reused", s.reused},
          {"failures", s.failed},
          {"evaluation_seconds", s.evaluation_seconds},
          {"wall_seconds", wall_seconds}};
}

std::string utc_timestamp() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[80];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                static_cast<int>(millis));
  return text;
}

}  // namespace benthic
