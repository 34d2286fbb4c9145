// The reflection protocol of every parameter struct.
//
// Each parameter struct (WorldParams, EvoParams, ...) has a member
//     template <class V> void visit(V& v);
// that calls, for each field, `v(ParamInfo{...}, field)` and, for each nested struct,
// `v.section("name", nested)`. Job-file parsing, validation of ranges, the `benthic job` dump and
// the generated key reference (docs/job-file.md) are all visitors, so a field documented here
// cannot drift from the field the code reads.
//
// Field types a visitor must accept: double, int, std::int64_t, bool, std::string, Vec3,
// std::vector<double>, std::vector<std::string>, std::vector<std::int64_t>, and any enum E for
// which `enum_names(E{})` (found by argument-dependent lookup) returns its name table.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string_view>
#include <utility>

namespace benthic {

struct ParamInfo {
  std::string_view key;   // the job-file key within its section, e.g. "incompressibility"
  std::string_view doc;   // one line: what it is, and the SPEC.md section that defines it
  std::string_view unit;  // "" when dimensionless
  double lo = -std::numeric_limits<double>::infinity();  // inclusive range, numbers and elements
  double hi = std::numeric_limits<double>::infinity();
  std::size_t size = 0;  // required number of elements of a list; 0 when any length is valid
};

// An enum's name table: pairs of (job-file spelling, value).
template <class E, std::size_t N>
using EnumNames = std::array<std::pair<std::string_view, E>, N>;

template <class E>
std::string_view enum_name(E value) {
  for (const auto& [name, v] : enum_names(E{}))
    if (v == value) return name;
  return "?";
}

template <class E>
std::optional<E> enum_from_name(std::string_view name) {
  for (const auto& [n, v] : enum_names(E{}))
    if (n == name) return v;
  return std::nullopt;
}

}  // namespace benthic
