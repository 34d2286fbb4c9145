#include "io/job/toml_guard.hpp"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <vector>

namespace benthic {
namespace {

// Skips the string starting at text[i] (a quote), counting the lines it spans; returns the index
// after it. An unterminated one-line string ends at its line's end (the parser reports it).
std::size_t skip_string(std::string_view text, std::size_t i, int& line) {
  const char quote = text[i];
  const bool basic = quote == '"';
  if (text.substr(i, 3) == std::string(3, quote)) {
    const std::string closing(3, quote);
    for (i += 3; i < text.size(); ++i) {
      if (basic && text[i] == '\\') {
        if (i + 1 < text.size() && text[i + 1] == '\n') ++line;
        ++i;
      } else if (text[i] == '\n') {
        ++line;
      } else if (text.substr(i, 3) == closing) {
        return i + 3;
      }
    }
    return i;
  }
  for (++i; i < text.size() && text[i] != '\n'; ++i) {
    if (basic && text[i] == '\\' && i + 1 < text.size() && text[i + 1] != '\n')
      ++i;
    else if (text[i] == quote)
      return i + 1;
  }
  return i;
}

std::string too_deep() {
  return "nested deeper than " + std::to_string(kMaxTomlNesting) +
         " levels (arrays, tables and dotted keys); a job file needs at most 4";
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// A decimal integer too large for 64 bits, which the parser would turn into another number
// (99999999999999999999 became 9223372036854775808): the reason, else nullopt.
std::optional<std::string> integer_problem(std::string_view token) {
  const bool negative = token.front() == '-';
  std::string digits;
  for (std::size_t k = (token.front() == '-' || token.front() == '+') ? 1 : 0; k < token.size();
       ++k) {
    if (token[k] == '_') continue;
    if (!is_digit(token[k])) return std::nullopt;  // a float, a date, hexadecimal...
    if (!digits.empty() || token[k] != '0') digits += token[k];
  }
  const std::string largest = negative ? "9223372036854775808" : "9223372036854775807";
  if (digits.size() < largest.size() || (digits.size() == largest.size() && digits <= largest))
    return std::nullopt;
  return "the integer " + std::string(token) +
         " does not fit in 64 bits (TOML integers are in [-9223372036854775808, "
         "9223372036854775807])";
}

}  // namespace

std::optional<std::size_t> invalid_utf8_offset(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char b = byte(i);
    std::size_t length = 0;
    std::uint32_t code = 0;
    if (b < 0x80) {
      ++i;
      continue;
    } else if ((b & 0xE0) == 0xC0) {
      length = 2, code = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      length = 3, code = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      length = 4, code = b & 0x07;
    } else {
      return i;
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) return i;
      code = (code << 6) | (byte(i + k) & 0x3F);
    }
    static constexpr std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += length;
  }
  return std::nullopt;
}

std::optional<TomlTextProblem> check_toml_text(std::string_view text) {
  if (const auto bad = invalid_utf8_offset(text)) {
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < *bad; ++i)
      if (text[i] == '\n') ++line, line_start = i + 1;
    char hex[8];
    std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[*bad]));
    return TomlTextProblem{line, "byte " + std::string(hex) + " at column " +
                                     std::to_string(*bad - line_start + 1) +
                                     " is not UTF-8 text (a job file must be UTF-8)"};
  }
  struct Open {
    char bracket;  // '[' or '{'
    int inside;    // the nesting level of what it holds
  };
  std::vector<Open> open;
  int line = 1;
  int top_level = 0;  // the level of the keys under the current [table] header
  bool line_start = true, key_mode = true;
  int key_dots = 0, value_level = 0;
  const auto key_base = [&] { return open.empty() ? top_level : open.back().inside; };
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') {
      ++line, ++i;
      if (open.empty()) line_start = key_mode = true, key_dots = 0;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
      continue;
    }
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      i = skip_string(text, i, line);
      continue;
    }
    if (open.empty() && line_start && c == '[') {  // a header, [a.b] or [[a.b]]
      const bool array = i + 1 < text.size() && text[i + 1] == '[';
      i += array ? 2 : 1;
      int dots = 0;
      while (i < text.size() && text[i] != ']' && text[i] != '\n') {
        if (text[i] == '"' || text[i] == '\'') {
          i = skip_string(text, i, line);
          continue;
        }
        dots += text[i] == '.' ? 1 : 0;
        ++i;
      }
      top_level = dots + 1 + (array ? 1 : 0);
      if (top_level > kMaxTomlNesting) return TomlTextProblem{line, too_deep()};
      while (i < text.size() && text[i] == ']') ++i;
      line_start = key_mode = false;
      continue;
    }
    line_start = false;
    if (!key_mode &&
        (is_digit(c) || ((c == '+' || c == '-') && i + 1 < text.size() && is_digit(text[i + 1])))) {
      std::size_t end = i + 1;
      while (end < text.size() &&
             (std::isalnum(static_cast<unsigned char>(text[end])) ||
              std::string_view("_.:+-").find(text[end]) != std::string_view::npos))
        ++end;
      if (auto problem = integer_problem(text.substr(i, end - i)))
        return TomlTextProblem{line, std::move(*problem)};
      i = end;
      continue;
    }
    ++i;
    if (key_mode) {
      if (c == '.' && key_base() + ++key_dots > kMaxTomlNesting)
        return TomlTextProblem{line, too_deep()};
      if (c == '=') {
        value_level = key_base() + key_dots + 1;
        key_mode = false, key_dots = 0;
      }
      if (c == '}' && !open.empty()) open.pop_back();  // {} (or a syntax error)
      continue;
    }
    if (c == '[' || c == '{') {
      const int inside = value_level + 1;
      if (inside > kMaxTomlNesting) return TomlTextProblem{line, too_deep()};
      open.push_back({c, inside});
      if (c == '{')
        key_mode = true, key_dots = 0;
      else
        value_level = inside;
    } else if (c == ',' && !open.empty()) {
      if (open.back().bracket == '{')
        key_mode = true, key_dots = 0;
      else
        value_level = open.back().inside;
    } else if ((c == ']' || c == '}') && !open.empty()) {
      open.pop_back();
      if (!open.empty() && open.back().bracket == '[') value_level = open.back().inside;
    }
  }
  return std::nullopt;
}

}  // namespace benthic
