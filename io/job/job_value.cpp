#include "io/job/job_value.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace benthic {

std::string shortest_number(double x) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  std::string text(buffer, end);
  // to_chars writes exponents as "e+07" / "e-06"; "e7" / "e-6" read back the same and read better.
  const auto e = text.find('e');
  if (e == std::string::npos) return text;
  std::string exponent = text.substr(e + 1);
  const bool negative = exponent[0] == '-';
  if (exponent[0] == '+' || exponent[0] == '-') exponent.erase(0, 1);
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return text.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

namespace {

std::string toml_float(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::string text = shortest_number(x);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string toml_string(const std::string& s) {
  std::string text = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        text += "\\\"";
        break;
      case '\\':
        text += "\\\\";
        break;
      case '\n':
        text += "\\n";
        break;
      case '\t':
        text += "\\t";
        break;
      case '\r':
        text += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char code[8];
          std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned>(c));
          text += code;
        } else {
          text += c;
        }
    }
  }
  return text + "\"";
}

// Range bounds of integer fields print as integers (1e7 is a float to a TOML reader's eye).
std::string bound_text(double bound, bool integral) {
  if (integral && std::abs(bound) < 9.2e18) return std::to_string(static_cast<std::int64_t>(bound));
  return shortest_number(bound);
}

std::optional<std::string> check_range(double x, const ParamInfo& info, bool integral) {
  if (x >= info.lo && x <= info.hi) return std::nullopt;
  if (std::isnan(x)) return std::string("must be a number, got nan");
  return "must be in " + range_text(info, integral) + ", got " + bound_text(x, integral);
}

std::optional<std::string> decode_integer(const toml::value& value, const ParamInfo& info,
                                          std::int64_t& out) {
  if (value.is_floating())
    return "expected an integer, got the float " + toml_float(value.as_floating());
  if (!value.is_integer()) return "expected an integer, got " + describe(value);
  if (auto error = check_range(static_cast<double>(value.as_integer()), info, true)) return error;
  out = value.as_integer();
  return std::nullopt;
}

// Lists: the length, then every element with the element's own decode (and the field's range).
template <class Element>
std::optional<std::string> decode_list(const toml::value& value, const ParamInfo& info,
                                       std::size_t size, std::vector<Element>& field) {
  if (!value.is_array()) return "expected " + type_name(info, field) + ", got " + describe(value);
  const auto& array = value.as_array();
  if (size != 0 && array.size() != size)
    return "expected " + std::to_string(size) + " elements, got " + std::to_string(array.size());
  std::vector<Element> decoded(array.size());
  for (std::size_t i = 0; i < array.size(); ++i)
    if (auto error = decode(array[i], info, decoded[i]))
      return "element " + std::to_string(i + 1) + ": " + *error;
  field = std::move(decoded);
  return std::nullopt;
}

template <class Element>
toml::value encode_list(const std::vector<Element>& field) {
  toml::array array;
  for (const auto& element : field) array.push_back(encode(element));
  return toml::value(std::move(array));
}

std::string list_type(const ParamInfo& info, std::string_view element) {
  if (info.size == 0) return "array of " + std::string(element) + "s";
  return "array of " + std::to_string(info.size) + " " + std::string(element) + "s";
}

}  // namespace

std::string toml_text(const toml::value& value) {
  switch (value.type()) {
    case toml::value_t::boolean:
      return value.as_boolean() ? "true" : "false";
    case toml::value_t::integer:
      return std::to_string(value.as_integer());
    case toml::value_t::floating:
      return toml_float(value.as_floating());
    case toml::value_t::string:
      return toml_string(value.as_string().str);
    case toml::value_t::array: {
      std::string text = "[";
      for (const auto& element : value.as_array())
        text += (text.size() > 1 ? ", " : "") + toml_text(element);
      return text + "]";
    }
    case toml::value_t::table: {
      std::string text = "{";
      for (const auto& [key, element] : value.as_table())
        text += (text.size() > 1 ? ", " : " ") + toml_string(key) + " = " + toml_text(element);
      return text + " }";
    }
    default:
      return toml::format(value);
  }
}

std::string describe(const toml::value& value) {
  switch (value.type()) {
    case toml::value_t::boolean:
      return "the boolean " + toml_text(value);
    case toml::value_t::integer:
      return "the integer " + toml_text(value);
    case toml::value_t::floating:
      return "the float " + toml_text(value);
    case toml::value_t::string:
      return "the string " + toml_text(value);
    case toml::value_t::array:
      return "an array of " + std::to_string(value.as_array().size()) + " elements";
    case toml::value_t::table:
      return "a table";
    case toml::value_t::empty:
      return "nothing (null)";
    default:
      return "a date or time";
  }
}

std::string range_text(const ParamInfo& info, bool integral) {
  const bool has_lo = std::isfinite(info.lo), has_hi = std::isfinite(info.hi);
  if (has_lo && has_hi)
    return "[" + bound_text(info.lo, integral) + ", " + bound_text(info.hi, integral) + "]";
  if (has_lo) return ">= " + bound_text(info.lo, integral);
  if (has_hi) return "<= " + bound_text(info.hi, integral);
  return "";
}

nlohmann::ordered_json to_json(const toml::value& value) {
  switch (value.type()) {
    case toml::value_t::boolean:
      return value.as_boolean();
    case toml::value_t::integer:
      return value.as_integer();
    case toml::value_t::floating:
      return value.as_floating();
    case toml::value_t::string:
      return value.as_string().str;
    case toml::value_t::array: {
      nlohmann::ordered_json array = nlohmann::ordered_json::array();
      for (const auto& element : value.as_array()) array.push_back(to_json(element));
      return array;
    }
    case toml::value_t::table: {
      nlohmann::ordered_json object = nlohmann::ordered_json::object();
      for (const auto& [key, element] : value.as_table()) object[key] = to_json(element);
      return object;
    }
    case toml::value_t::empty:
      return nullptr;
    default:
      return toml::format(value);
  }
}

toml::value from_json(const nlohmann::ordered_json& json) {
  switch (json.type()) {
    case nlohmann::ordered_json::value_t::boolean:
      return toml::value(json.get<bool>());
    case nlohmann::ordered_json::value_t::number_integer:
      return toml::value(json.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_unsigned:
      if (json.get<std::uint64_t>() > std::numeric_limits<std::int64_t>::max())
        return toml::value(json.get<double>());
      return toml::value(json.get<std::int64_t>());
    case nlohmann::ordered_json::value_t::number_float:
      return toml::value(json.get<double>());
    case nlohmann::ordered_json::value_t::string:
      return toml::value(json.get<std::string>());
    case nlohmann::ordered_json::value_t::array: {
      toml::array array;
      for (const auto& element : json) array.push_back(from_json(element));
      return toml::value(std::move(array));
    }
    case nlohmann::ordered_json::value_t::object: {
      toml::table table;
      for (const auto& [key, element] : json.items()) table.emplace(key, from_json(element));
      return toml::value(std::move(table));
    }
    default:
      return toml::value();
  }
}

std::string type_name(const ParamInfo&, const double&) {
  return "float";
}
std::string type_name(const ParamInfo&, const int&) {
  return "integer";
}
std::string type_name(const ParamInfo&, const std::int64_t&) {
  return "integer";
}
std::string type_name(const ParamInfo&, const bool&) {
  return "boolean";
}
std::string type_name(const ParamInfo&, const std::string&) {
  return "string";
}
std::string type_name(const ParamInfo&, const Vec3&) {
  return "array of 3 floats";
}
std::string type_name(const ParamInfo& info, const std::vector<double>&) {
  return list_type(info, "float");
}
std::string type_name(const ParamInfo& info, const std::vector<std::string>&) {
  return list_type(info, "string");
}
std::string type_name(const ParamInfo& info, const std::vector<std::int64_t>&) {
  return list_type(info, "integer");
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo& info, double& field) {
  double x = 0;
  if (value.is_floating()) {
    x = value.as_floating();
  } else if (value.is_integer()) {
    x = static_cast<double>(value.as_integer());  // `duration = 100` means 100.0
  } else {
    return "expected a float, got " + describe(value);
  }
  if (auto error = check_range(x, info, false)) return error;
  field = x;
  return std::nullopt;
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo& info, int& field) {
  std::int64_t x = 0;
  if (auto error = decode_integer(value, info, x)) return error;
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
    return "does not fit in a 32-bit integer, got " + std::to_string(x);
  field = static_cast<int>(x);
  return std::nullopt;
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::int64_t& field) {
  return decode_integer(value, info, field);
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo&, bool& field) {
  if (!value.is_boolean()) return "expected a boolean (true or false), got " + describe(value);
  field = value.as_boolean();
  return std::nullopt;
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo&, std::string& field) {
  if (!value.is_string()) return "expected a string, got " + describe(value);
  field = value.as_string().str;
  return std::nullopt;
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo& info, Vec3& field) {
  std::vector<double> xyz;
  if (auto error = decode_list(value, info, 3, xyz)) return error;
  field = Vec3(xyz[0], xyz[1], xyz[2]);
  return std::nullopt;
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::vector<double>& field) {
  return decode_list(value, info, info.size, field);
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::vector<std::string>& field) {
  return decode_list(value, info, info.size, field);
}

std::optional<std::string> decode(const toml::value& value, const ParamInfo& info,
                                  std::vector<std::int64_t>& field) {
  return decode_list(value, info, info.size, field);
}

toml::value encode(double field) {
  return toml::value(field);
}
toml::value encode(int field) {
  return toml::value(static_cast<std::int64_t>(field));
}
toml::value encode(std::int64_t field) {
  return toml::value(field);
}
toml::value encode(bool field) {
  return toml::value(field);
}
toml::value encode(const std::string& field) {
  return toml::value(field);
}
toml::value encode(const Vec3& field) {
  return encode_list(std::vector<double>{field.x(), field.y(), field.z()});
}
toml::value encode(const std::vector<double>& field) {
  return encode_list(field);
}
toml::value encode(const std::vector<std::string>& field) {
  return encode_list(field);
}
toml::value encode(const std::vector<std::int64_t>& field) {
  return encode_list(field);
}

}  // namespace benthic
