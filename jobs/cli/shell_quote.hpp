// A path or word as one argument of a `sh -c` command line (std::system, popen): in single
// quotes, each single quote of it written as '\''.
#pragma once

#include <string>

namespace benthic {

inline std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}
inline std::string shell_quoted(const char* text) {
  return shell_quoted(std::string(text));
}

}  // namespace benthic
