// The job file's [environment] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// What the ground's force threshold sees (SPEC §2.4).
enum class ThresholdSees { total, external };
inline constexpr EnumNames<ThresholdSees, 2> enum_names(ThresholdSees) {
  return {{{"total", ThresholdSees::total}, {"external", ThresholdSees::external}}};
}

// [environment]: forces of the sea and ground (SPEC §2.4).
struct EnvironmentParams {
  double buoyancy = 10.0;            // upward force per unit mass on cells with y > 0
  double viscosity = 0.0005;         // eta of the Stokes drag -6 pi eta R_d v (cells with y >= 0)
  double angular_damping = 50.0;     // torque -c * omega on every cell
  double ground_threshold = 0.0002;  // F_th = ground_threshold * pi * R_d^2
  ThresholdSees threshold_sees = ThresholdSees::total;
  bool delay_external_forces = false;  // 2016: buoyancy and drag of step t applied at t + 1

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"buoyancy", "upward force per unit mass on cells with y > 0", "force/mass", 0, 1e6},
      buoyancy);
    v(ParamInfo{"viscosity", "eta of the water's Stokes drag -6 pi eta R_d v", "", 0, 1e3},
      viscosity);
    v(ParamInfo{"angular_damping", "torque -c omega on every cell", "", 0, 1e6}, angular_damping);
    v(ParamInfo{"ground_threshold", "F_th = ground_threshold * pi * R_d^2: the mud's yield force",
                "", 0, 1e3},
      ground_threshold);
    v(ParamInfo{"threshold_sees",
                "the force the ground threshold acts on: total (paper) or external (2016)"},
      threshold_sees);
    v(ParamInfo{"delay_external_forces",
                "apply buoyancy and drag computed at step t at step t + 1 (2016)"},
      delay_external_forces);
  }
};

}  // namespace benthic
