// Checks a job file's text before the TOML parser sees it: the parser recurses once per level of
// nesting, so a file 20,000 arrays deep overflows the stack (SIGSEGV), and 5,000 inline tables
// deep takes more than 10 s. A job needs 4 levels at most; the limit is far above that and far
// below what the parser survives. Bytes that are not UTF-8 are reported here too, by line and
// column, where the parser would call them an invalid key.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace benthic {

// The deepest nesting a job file may have: arrays, tables (inline, headers) and dotted keys.
inline constexpr int kMaxTomlNesting = 64;

struct TomlTextProblem {
  int line = 0;  // 1-based
  std::string reason;
};

// The first problem of `text`: nesting deeper than kMaxTomlNesting or a byte sequence that is
// not UTF-8; nullopt when there is none. Linear in the text, no recursion.
std::optional<TomlTextProblem> check_toml_text(std::string_view text);

// The first byte offset at which `text` stops being valid UTF-8 (overlong forms, surrogates and
// code points past U+10FFFF included), or nullopt when all of it is.
std::optional<std::size_t> invalid_utf8_offset(std::string_view text);

}  // namespace benthic
