// The job file's [morphogen] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include <vector>

#include "engine/core/param_info.hpp"

namespace benthic {

// Where morphogens are emitted from (SPEC §5.5).
enum class MorphogenSources { exact, binned };
inline constexpr EnumNames<MorphogenSources, 2> enum_names(MorphogenSources) {
  return {{{"exact", MorphogenSources::exact}, {"binned", MorphogenSources::binned}}};
}

// [morphogen]: three diffusing signals (SPEC §5.5).
struct MorphogenParams {
  std::vector<double> spreading{20000.0, 20000.0, 10000.0};  // s_m, one per morphogen
  MorphogenSources sources = MorphogenSources::exact;
  double bin_size = 80.0;       // cube size of the binned sources
  int refresh_interval = 5;     // a cell re-senses its morphogens every this many steps
  double gradient_step = 40.0;  // half step of the central differences

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"spreading", "s_m of each of the 3 morphogens: I = sum E / (d^2 / s_m + 1)",
                "length^2", 1e-9, 1e12, 3},
      spreading);
    v(ParamInfo{"sources", "exact (every cell emits) or binned (2016: mean per 80-cube)"}, sources);
    v(ParamInfo{"bin_size", "cube size of the binned sources", "length", 1e-3, 1e6}, bin_size);
    v(ParamInfo{"refresh_interval", "steps between two refreshes of a cell's sensed morphogens",
                "steps", 1, 1e6},
      refresh_interval);
    v(ParamInfo{"gradient_step", "half step of the central differences of the gradients", "length",
                1e-6, 1e4},
      gradient_step);
  }
};

}  // namespace benthic
