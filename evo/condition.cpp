#include "evo/condition.hpp"

#include <stdexcept>

namespace benthic {

std::string_view descriptor_name(Descriptor descriptor) {
  switch (descriptor) {
    case Descriptor::nm0:
      return "nm0";
    case Descriptor::nm1:
      return "nm1";
    case Descriptor::nm2:
      return "nm2";
    case Descriptor::none:
      break;
  }
  return "none";
}

std::vector<double> descriptor_values(const Descriptors& measured, Descriptor which) {
  switch (which) {
    case Descriptor::nm0:
      return {measured.nm0.begin(), measured.nm0.end()};
    case Descriptor::nm1:
      return {measured.nm1.begin(), measured.nm1.end()};
    case Descriptor::nm2:
      return measured.nm2;
    case Descriptor::none:
      break;
  }
  return {};
}

Condition parse_condition(std::string_view name, const NoveltyParams& novelty) {
  auto novelty_condition = [&](Descriptor descriptor, double threshold) {
    return Condition{
        std::string(name), {Objective::survival, Objective::novelty}, descriptor, threshold};
  };
  if (name == "survival") return Condition{std::string(name), {Objective::survival}};
  if (name == "nm0") return novelty_condition(Descriptor::nm0, novelty.nm0_threshold);
  if (name == "nm1") return novelty_condition(Descriptor::nm1, novelty.nm1_threshold);
  if (name == "nm2") return novelty_condition(Descriptor::nm2, novelty.nm2_threshold);

  std::string valid;
  for (std::string_view n : kConditionNames) valid += (valid.empty() ? "" : ", ") + std::string(n);
  throw std::invalid_argument("unknown condition \"" + std::string(name) +
                              "\"; valid conditions: " + valid);
}

}  // namespace benthic
