// The job file's [energy] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// [energy]: spending and Darcy transfer (SPEC §4).
struct EnergyParams {
  double quiescent_rate = 0.012;    // spent per time unit, each energy, quiescent or deciding
  double growing_rate = 0.0144;     // spent per time unit, each energy, while growing (2016: 0.015)
  double permeability = 0.04;       // k of Darcy's law
  double viscosity = 1.0;           // mu of Darcy's law
  double absorption_length = 40.0;  // L of light and nutrient absorption (the base radius)

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"quiescent_rate", "each energy spent per time unit by a quiescent cell",
                "energy/time", 0, 1e3},
      quiescent_rate);
    v(ParamInfo{"growing_rate", "each energy spent per time unit by a growing cell", "energy/time",
                0, 1e3},
      growing_rate);
    v(ParamInfo{"permeability", "k of Darcy's law Q = -dt k A dp / max(1, mu max(1, L))", "", 0,
                1e3},
      permeability);
    v(ParamInfo{"viscosity", "mu of Darcy's law", "", 1e-9, 1e6}, viscosity);
    v(ParamInfo{"absorption_length", "L of light and nutrient absorption (the base radius)",
                "length", 0, 1e6},
      absorption_length);
  }
};

}  // namespace benthic
