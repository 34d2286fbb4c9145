// The job file's [mechanics] section of WorldParams (engine/core/world_params.hpp): each field
// with its unit, job-file key and range. Member defaults are the `paper` preset.
#pragma once

#include "engine/core/param_info.hpp"

namespace benthic {

// How the dynamic radius is damped (SPEC §3.1).
enum class RadiusDamping { damping, spring_to_base };
inline constexpr EnumNames<RadiusDamping, 2> enum_names(RadiusDamping) {
  return {{{"damping", RadiusDamping::damping}, {"spring-to-base", RadiusDamping::spring_to_base}}};
}

// [mechanics]: volume conservation and collisions (SPEC §3.1, §3.2).
struct MechanicsParams {
  double incompressibility = 0.003;  // I: F_v = I (V_r - V)
  double membrane_stiffness = 3.0;   // F_a = stiffness (A - A_r)
  double radius_damping = 5.0;       // C
  RadiusDamping radius_damping_mode = RadiusDamping::damping;
  double max_radius_factor = 2.0;         // R_d in [R_r, factor * R_r]
  double mass_per_volume = 0.04;          // m = mass_per_volume * v
  double inertia_factor = 0.4;            // moment of inertia = factor * m * R_r^2
  double collision_factor = 1.0;          // |F| = factor * A_c (P_a + P_b) (2016: 0.5)
  double collision_damping = 0.0;         // C_col, on the relative normal velocity
  double contact_tolerance = 0.99999999;  // a contact needs d < tol * (sum of membrane distances)
  double min_volume_fraction = 0.1;       // V >= fraction * V_r
  double min_area_fraction = 0.1;         // A >= fraction * A_r

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"incompressibility", "I: volume force F_v = I (V_r - V)", "", 0, 1e3},
      incompressibility);
    v(ParamInfo{"membrane_stiffness", "area force F_a = stiffness (A - A_r)", "", 0, 1e3},
      membrane_stiffness);
    v(ParamInfo{"radius_damping", "C, the damping of the dynamic radius", "", 0, 1e6},
      radius_damping);
    v(ParamInfo{"radius_damping_mode",
                "damping (paper: toward last step's radius) or spring-to-base (2016: toward 40)"},
      radius_damping_mode);
    v(ParamInfo{"max_radius_factor", "the dynamic radius lies in [R_r, factor R_r]", "", 1, 100},
      max_radius_factor);
    v(ParamInfo{"mass_per_volume", "mass = mass_per_volume * relative volume", "mass", 1e-9, 1e6},
      mass_per_volume);
    v(ParamInfo{"inertia_factor", "moment of inertia = factor m R_r^2", "", 1e-6, 10},
      inertia_factor);
    v(ParamInfo{"collision_factor", "collision force = factor A_c (P_a + P_b) (2016: 0.5)", "", 0,
                1e3},
      collision_factor);
    v(ParamInfo{"collision_damping", "C_col, damping of the relative normal velocity", "", 0, 1e6},
      collision_damping);
    v(ParamInfo{"contact_tolerance",
                "a contact forms when d < tolerance * (sum of membrane distances)", "", 0.5, 1},
      contact_tolerance);
    v(ParamInfo{"min_volume_fraction", "the computed volume is at least fraction V_r", "", 0, 1},
      min_volume_fraction);
    v(ParamInfo{"min_area_fraction", "the computed area is at least fraction A_r", "", 0, 1},
      min_area_fraction);
  }
};

}  // namespace benthic
