#include "io/store/descriptor_names.hpp"

#include "engine/world/descriptors.hpp"
#include "evo/condition.hpp"

namespace benthic {
namespace {

std::vector<std::string> generic(std::size_t dimension) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < dimension; ++i) names.push_back("descriptor_" + std::to_string(i));
  return names;
}

// The descriptor a run of `condition` stores, from the table of conditions (Nm0 for a condition
// the table does not know, as files have always been read).
const DescriptorShape& stored_shape(const std::string& condition) {
  const ConditionRow* row = find_condition(condition);
  return shape_of(row != nullptr ? row->measured : Descriptor::nm0);
}

}  // namespace

std::string stored_descriptor_of(const std::string& condition) {
  return std::string(stored_shape(condition).name);
}

std::vector<std::string> descriptor_names(const std::string& condition, std::size_t dimension) {
  std::vector<std::string> names = stored_shape(condition).value_names(dimension);
  return names.empty() && dimension > 0 ? generic(dimension) : names;
}

}  // namespace benthic
