#include "io/descriptor_names.hpp"

#include <cmath>

#include "engine/world/descriptors.hpp"

namespace benthic {
namespace {

constexpr std::size_t kSnapshotCount = kSnapshots;

std::vector<std::string> generic(std::size_t dimension) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < dimension; ++i) names.push_back("descriptor_" + std::to_string(i));
  return names;
}

}  // namespace

std::string stored_descriptor_of(const std::string& condition) {
  if (condition == "nm1" || condition == "nm2") return condition;
  return "nm0";
}

std::vector<std::string> descriptor_names(const std::string& condition, std::size_t dimension) {
  const std::string which = stored_descriptor_of(condition);
  if (which == "nm0") {
    if (dimension != 3) return generic(dimension);
    return {"nm0_survival", "nm0_max_cells", "nm0_lowest_centre"};
  }
  if (which == "nm1") {
    if (dimension != 2 * kSnapshotCount) return generic(dimension);
    std::vector<std::string> names;
    for (std::size_t k = 0; k < kSnapshotCount; ++k) {
      names.push_back("nm1_s" + std::to_string(k) + "_cells");
      names.push_back("nm1_s" + std::to_string(k) + "_min_y");
    }
    return names;
  }
  const std::size_t pixels = dimension / kSnapshotCount;
  const auto side = static_cast<std::size_t>(std::llround(std::sqrt(static_cast<double>(pixels))));
  if (dimension == 0 || pixels * kSnapshotCount != dimension || side * side != pixels)
    return generic(dimension);
  std::vector<std::string> names;
  for (std::size_t k = 0; k < kSnapshotCount; ++k)
    for (std::size_t row = 0; row < side; ++row)
      for (std::size_t column = 0; column < side; ++column)
        names.push_back("nm2_s" + std::to_string(k) + "_r" + std::to_string(row) + "_c" +
                        std::to_string(column));
  return names;
}

}  // namespace benthic
