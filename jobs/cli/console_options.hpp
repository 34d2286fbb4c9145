// How `benthic run` and `benthic resume` print their progress (--quiet, --progress).
#pragma once

namespace benthic {

enum class ProgressStyle { lines, bar };

struct ConsoleOptions {
  ProgressStyle style = ProgressStyle::lines;
  bool quiet = false;  // overall lines only
};

}  // namespace benthic
