// The job file's [growth] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// A daughter's membrane in its first step (SPEC §3.1, §8).
enum class DaughterMembrane { fresh, mother_copy };
inline constexpr EnumNames<DaughterMembrane, 2> enum_names(DaughterMembrane) {
  return {{{"fresh", DaughterMembrane::fresh}, {"mother-copy", DaughterMembrane::mother_copy}}};
}

// [growth]: growth and division (SPEC §5.2).
struct GrowthParams {
  double rate_mean = 0.35;       // relative volume gained per time unit (mean of the normal)
  double rate_sd = 0.175;        // its standard deviation
  double division_volume = 2.0;  // a growing cell divides when its relative volume reaches it
  double offset_factor = 1.1;    // s = factor * min(max_offset, distance to the nearest plane)
  double max_offset = 40.0;
  double mother_shift = 0.1;          // the mother moves by -shift * s along the axis
  double dn_axis_sign = -1.0;         // sign applied to the nutrient gradient for the division axis
  double parallel_tolerance = 1e-11;  // gradients with |g_i . g_0| >= 1 - tol are parallel
  // fresh: a rest sphere with no pressure; mother-copy (2016): the mother's pressure, area and
  // volume until the daughter's first physics update.
  DaughterMembrane daughter_membrane = DaughterMembrane::fresh;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"rate_mean", "mean relative volume gained per time unit while growing", "1/time", 0,
                1e3},
      rate_mean);
    v(ParamInfo{"rate_sd", "standard deviation of the growth rate", "1/time", 0, 1e3}, rate_sd);
    v(ParamInfo{"division_volume", "relative volume at which a growing cell divides", "", 1, 100},
      division_volume);
    v(ParamInfo{"offset_factor", "daughter offset s = factor min(max_offset, distance to plane)",
                "", 0, 100},
      offset_factor);
    v(ParamInfo{"max_offset", "upper bound of the distance in the daughter offset", "length", 0,
                1e4},
      max_offset);
    v(ParamInfo{"mother_shift", "the mother moves by -shift s along the division axis", "", 0, 10},
      mother_shift);
    v(ParamInfo{"dn_axis_sign", "sign applied to the nutrient gradient for the d_n axis", "", -1,
                1},
      dn_axis_sign);
    v(ParamInfo{"parallel_tolerance", "gradients are parallel when |g_i . g_0| >= 1 - tolerance",
                "", 0, 1},
      parallel_tolerance);
    v(ParamInfo{"daughter_membrane",
                "a daughter's membrane until its first update: fresh (a rest sphere, pressure 0) "
                "or mother-copy (2016: the mother's pressure, area and volume)"},
      daughter_membrane);
  }
};

}  // namespace benthic
