// The experimental conditions of the paper (SPEC.md §7, "Conditions"): what a run maximises and,
// for novelty runs, which behaviour descriptor it compares and its archive threshold.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "engine/world/descriptors.hpp"
#include "evo/evo_params.hpp"

namespace benthic {

enum class Objective { survival, novelty };

// Behaviour descriptors measured during an evaluation (SPEC §7, "Descriptors").
enum class Descriptor { none, nm0, nm1, nm2 };

// "none", "nm0", "nm1", "nm2".
std::string_view descriptor_name(Descriptor descriptor);

// The values of `which` out of all the descriptors a simulation measured (empty for none): what
// a run of that condition stores and compares.
std::vector<double> descriptor_values(const Descriptors& measured, Descriptor which);

inline constexpr std::array<std::string_view, 4> kConditionNames{"survival", "nm0", "nm1", "nm2"};

struct Condition {
  std::string name;
  std::vector<Objective> objectives;  // {survival} or {survival, novelty}
  Descriptor descriptor = Descriptor::none;
  double archive_threshold = 0.0;  // novelty above it enters the archive (novelty runs only)

  bool uses_novelty() const { return descriptor != Descriptor::none; }
};

// The condition of that name, with its threshold from `novelty`. Throws std::invalid_argument
// naming the valid conditions when `name` is none of kConditionNames.
Condition parse_condition(std::string_view name, const NoveltyParams& novelty);

}  // namespace benthic
