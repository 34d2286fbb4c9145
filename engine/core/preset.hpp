// The two named parameter sets of SPEC.md: `paper` (the default) and `original-2016`.
// A preset is a set of overrides applied to the structs' member defaults (which are `paper`'s).
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

enum class Preset { paper, original_2016 };

inline constexpr EnumNames<Preset, 2> enum_names(Preset) {
  return {{{"paper", Preset::paper}, {"original-2016", Preset::original_2016}}};
}

}  // namespace benthic
