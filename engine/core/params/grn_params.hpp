// The job file's [grn] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// How affinities pair tags (SPEC §6).
enum class AffinityRule { paper, original_2016 };
inline constexpr EnumNames<AffinityRule, 2> enum_names(AffinityRule) {
  return {{{"paper", AffinityRule::paper}, {"original-2016", AffinityRule::original_2016}}};
}

// [grn]: the artificial gene regulatory network (SPEC §5.3, §6).
struct GrnParams {
  bool bias_input = false;  // a tenth input with constant concentration 1 (2016)
  AffinityRule affinity = AffinityRule::paper;
  int precision = 32;  // tags are integers in [0, precision]
  double initial_concentration = 0.5;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"bias_input", "add a constant input of concentration 1 (2016: 10 inputs)"},
      bias_input);
    v(ParamInfo{"affinity",
                "paper: target's enh/inh against regulator's id; original-2016: the reverse"},
      affinity);
    v(ParamInfo{"precision", "tags are integers in [0, precision]", "", 1, 1000}, precision);
    v(ParamInfo{"initial_concentration", "every protein's concentration at the start", "", 0, 1},
      initial_concentration);
  }
};

}  // namespace benthic
