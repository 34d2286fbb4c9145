// DIR/events.jsonl: an append-only log of an experiment, one JSON object per line, each written
// with one write(2) on a file opened O_APPEND, so that a follower (`tail -f`, a dashboard, a
// script) sees whole lines as soon as they happen and a killed job leaves every line it wrote.
// Every line starts with "time" (UTC, ISO 8601, milliseconds) and "event"; docs/mpi-farm.md,
// "events.jsonl", lists the events and their keys.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "evo/generation_stats.hpp"

namespace benthic {

class EventLog {
 public:
  // Opens (or creates) `path` for appending; StoreError naming it when it cannot.
  explicit EventLog(std::filesystem::path path);
  ~EventLog();
  EventLog(EventLog&& other) noexcept;
  EventLog& operator=(EventLog&&) = delete;
  EventLog(const EventLog&) = delete;

  // Appends {"time": now, "event": event, ...fields} as one line.
  void append(const std::string& event, const nlohmann::ordered_json& fields);

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

// The fields of a "generation" line: the statistics row of `run`'s generation and its wall time.
nlohmann::ordered_json generation_fields(const std::string& run, const GenerationStats& stats,
                                         double wall_seconds);

// UTC now as 2026-12-17T21:03:05.123Z.
std::string utc_timestamp();

}  // namespace benthic
