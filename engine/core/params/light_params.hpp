// The job file's [light] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// [light]: light from above, with shadows (SPEC §2.3).
struct LightParams {
  double intensity = 1.0;      // sun intensity
  double lit_above = 50.0;     // only cells whose centre is above this are lit or cast shadows
  double full_height = 400.0;  // intensity at height y: intensity * min(1, y / full_height)
  double column = 40.0;        // width of the shadow grid's square columns

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"intensity", "sun intensity", "energy/time", 0, 1e6}, intensity);
    v(ParamInfo{"lit_above", "only cells with their centre above this height are lit or shade",
                "length", -1e6, 1e6},
      lit_above);
    v(ParamInfo{"full_height", "light at height y is intensity * min(1, y / full_height)", "length",
                1e-6, 1e6},
      full_height);
    v(ParamInfo{"column", "width of the square columns of the shadow grid", "length", 1e-3, 1e6},
      column);
  }
};

}  // namespace benthic
