#include "evo/condition.hpp"

#include <array>
#include <stdexcept>

namespace benthic {
namespace {

constexpr std::array<ConditionRow, 4> kConditions{{
    {"survival", false, Descriptor::nm0, nullptr},
    {"nm0", true, Descriptor::nm0, &NoveltyParams::nm0_threshold},
    {"nm1", true, Descriptor::nm1, &NoveltyParams::nm1_threshold},
    {"nm2", true, Descriptor::nm2, &NoveltyParams::nm2_threshold},
}};

}  // namespace

std::span<const ConditionRow> condition_rows() {
  return kConditions;
}

const ConditionRow* find_condition(std::string_view name) {
  for (const ConditionRow& row : kConditions)
    if (row.name == name) return &row;
  return nullptr;
}

std::string condition_names() {
  std::string names;
  for (const ConditionRow& row : kConditions)
    names += (names.empty() ? "" : ", ") + std::string(row.name);
  return names;
}

Condition parse_condition(std::string_view name, const NoveltyParams& novelty) {
  const ConditionRow* row = find_condition(name);
  if (row == nullptr)
    throw std::invalid_argument("unknown condition \"" + std::string(name) +
                                "\"; valid conditions: " + condition_names());
  Condition condition{std::string(name), {Objective::survival}, row->measured, 0.0, row->novelty};
  if (row->novelty) {
    condition.objectives.push_back(Objective::novelty);
    condition.archive_threshold = novelty.*row->threshold;
  }
  return condition;
}

std::size_t stored_descriptor_dimension(std::string_view condition,
                                        const DescriptorParams& params) {
  const ConditionRow* row = find_condition(condition);
  return row == nullptr ? 0 : shape_of(row->measured).dimension(params);
}

}  // namespace benthic
