// How each parameter type is spelt in a job file: its type's name, how a TOML value is checked and
// converted into it (or why it cannot be), and the TOML value it writes. The job-file reader,
// writer and reference are all built from these, one overload per field type of param_info.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>
#include <toml.hpp>

#include "engine/core/param_info.hpp"
#include "engine/core/vec.hpp"

namespace benthic {

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  enum_names(e);
};

// Fields whose ranges are integers, so that ranges print as "[1, 10000000]" rather than "1e7".
template <class T>
inline constexpr bool integral_param = std::is_same_v<T, int> || std::is_same_v<T, std::int64_t> ||
                                       std::is_same_v<T, std::vector<std::int64_t>>;

// Fields that --set accepts unquoted: `--set mechanics.radius_damping_mode=spring-to-base`.
template <class T>
inline constexpr bool takes_bare_text = std::is_same_v<T, std::string> || NamedEnum<T>;

// The shortest decimal text that reads back as exactly x: "0.1", "1e-6", "20000".
std::string shortest_number(double x);
// An inline TOML value (floats always carry a '.' or an exponent, strings are quoted).
std::string toml_text(const toml::value& value);
// A value as a message names it: "the float 2.5", "the string \"abc\"".
std::string describe(const toml::value& value);
// "[1, 1000]", ">= 0", or "" when any number is valid.
std::string range_text(const ParamInfo& info, bool integral);

nlohmann::ordered_json to_json(const toml::value& value);
toml::value from_json(const nlohmann::ordered_json& json);

// type_name(info, field): how the reference and the messages call the field's type.
std::string type_name(const ParamInfo& info, const double&);
std::string type_name(const ParamInfo& info, const int&);
std::string type_name(const ParamInfo& info, const std::int64_t&);
std::string type_name(const ParamInfo& info, const bool&);
std::string type_name(const ParamInfo& info, const std::string&);
std::string type_name(const ParamInfo& info, const Vec3&);
std::string type_name(const ParamInfo& info, const std::vector<double>&);
std::string type_name(const ParamInfo& info, const std::vector<std::string>&);
std::string type_name(const ParamInfo& info, const std::vector<std::int64_t>&);

// decode(value, info, field): stores the value in field and returns nothing, or leaves field
// unchanged and returns why the value is not valid (type, range, length).
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info, double& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info, int& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::int64_t& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info, bool& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::string& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info, Vec3& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::vector<double>& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::vector<std::string>& field);
std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::vector<std::int64_t>& field);

toml::value encode(double field);
toml::value encode(int field);
toml::value encode(std::int64_t field);
toml::value encode(bool field);
toml::value encode(const std::string& field);
toml::value encode(const Vec3& field);
toml::value encode(const std::vector<double>& field);
toml::value encode(const std::vector<std::string>& field);
toml::value encode(const std::vector<std::int64_t>& field);

// Enums are TOML strings, spelt as in their name table.
template <NamedEnum E>
std::string enum_choices(E) {
  std::string text;
  for (const auto& [name, value] : enum_names(E{}))
    text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

template <NamedEnum E>
std::string type_name(const ParamInfo&, const E& field) {
  return "one of " + enum_choices(field);
}

template <NamedEnum E>
std::optional<std::string> decode(const toml::value& value, const ParamInfo&, E& field) {
  if (!value.is_string())
    return "expected a string, one of " + enum_choices(field) + "; got " + describe(value);
  const auto parsed = enum_from_name<E>(value.as_string().str);
  if (!parsed)
    return "unknown value \"" + value.as_string().str + "\"; valid values: " + enum_choices(field);
  field = *parsed;
  return std::nullopt;
}

template <NamedEnum E>
toml::value encode(E field) {
  return toml::value(std::string(enum_name(field)));
}

}  // namespace benthic
