// The job file's [nutrient] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// [nutrient]: sources in the ground (SPEC §2.2).
struct NutrientParams {
  int sources = 200;                 // N_s, source 0 (at the seed) included
  double quantity = 0.03;            // Q_n
  double depth_coefficient = 0.035;  // C_n
  double depth_exponent = 1.5;       // P_n
  double depth_offset = 0.0;         // depth of a source = |y + depth_offset|
  double reach = 240.0;              // R_t0
  int reach_exponent = 1;            // reach term (d / R_t0)^e * r * kappa
  double sense_below = -50.0;        // a point with y above this senses no nutrient
  double gradient_kappa = 3.0;       // kappa of the reach term for the gradient
  double gradient_step = 40.0;       // central-difference half step of the gradient (SPEC 5.5)
  double field_half_width = 850.0;   // sources have x, z in [-w, w)
  double field_top = -100.0;         // sources have y in [top - depth, top)
  double field_depth = 1000.0;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"sources", "number of nutrient sources N_s, source 0 at the seed included", "", 1,
                1e6},
      sources);
    v(ParamInfo{"quantity", "Q_n: content of source 0, and the scale of every content", "energy", 0,
                1e6},
      quantity);
    v(ParamInfo{"depth_coefficient", "C_n: content = Q_n (1 + C_n depth^P_n)", "", -1e3, 1e3},
      depth_coefficient);
    v(ParamInfo{"depth_exponent", "P_n: content = Q_n (1 + C_n depth^P_n)", "", 0, 10},
      depth_exponent);
    v(ParamInfo{"depth_offset", "the depth of a source is |y + depth_offset| (2016: 100)", "length",
                -1e5, 1e5},
      depth_offset);
    v(ParamInfo{"reach", "R_t0: the reach radius of a full source", "length", 1e-6, 1e6}, reach);
    v(ParamInfo{"reach_exponent", "exponent of (d / R_t0) in the reach term (2016: 2)", "", 1, 2},
      reach_exponent);
    v(ParamInfo{"sense_below", "points above this height sense no nutrient", "length", -1e6, 1e6},
      sense_below);
    v(ParamInfo{"gradient_kappa", "kappa of the reach term when sampling the gradient", "", 0, 1e3},
      gradient_kappa);
    v(ParamInfo{"gradient_step", "half step of the central differences of the gradient", "length",
                1e-6, 1e4},
      gradient_step);
    v(ParamInfo{"field_half_width", "sources are placed with x, z in [-w, w)", "length", 0, 1e6},
      field_half_width);
    v(ParamInfo{"field_top", "sources are placed with y in [top - depth, top)", "length", -1e6, 0},
      field_top);
    v(ParamInfo{"field_depth", "sources are placed with y in [top - depth, top)", "length", 0, 1e6},
      field_depth);
  }
};

}  // namespace benthic
