// WorldParams: the constant description of the cell world (SPEC.md §1-§6), one struct per
// concern, each field with its unit, job-file key and range. Member defaults are the `paper`
// preset; `world_params(Preset)` applies the `original-2016` overrides.
//
// Every quirk of the 2016 code is a parameter too (an enum or a number), so that the engine has
// no `if (preset == ...)` anywhere: the preset only chooses values.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/param_info.hpp"
#include "engine/core/preset.hpp"
#include "engine/core/vec.hpp"

namespace benthic {

// Where each cell's random numbers come from (SPEC §8).
enum class NoiseKeying { birth_position, genome };
inline constexpr EnumNames<NoiseKeying, 2> enum_names(NoiseKeying) {
  return {{{"birth_position", NoiseKeying::birth_position}, {"genome", NoiseKeying::genome}}};
}

// Which cells' birth_position seeds world.noise_seed is added to (SPEC 8): every cell's (the
// seed's and each daughter's trunc(x y + z)), or the seed cell's alone, as the 2016 program was
// reseeded for tests/data/reference-2016/reseeded_outcomes.csv (its daughters kept their
// position seeds, and so the draws of the default run wherever they were born at its places).
enum class NoiseSeedScope { every_cell, seed_cell };
inline constexpr EnumNames<NoiseSeedScope, 2> enum_names(NoiseSeedScope) {
  return {{{"every_cell", NoiseSeedScope::every_cell}, {"seed_cell", NoiseSeedScope::seed_cell}}};
}

// [world]: time, stop conditions, the seed cell, the cells' noise (SPEC §1, §2.1, §8).
struct SimulationParams {
  double dt = 1.0 / 150.0;        // time step
  double duration = 500.0;        // the run stops when the clock exceeds it
  int max_cells = 1000;           // the run stops as soon as there are more cells
  std::int64_t seed = 1000;       // world.seed: nutrient layout and every evaluation's streams
  Vec3 seed_position{0, -80, 0};  // where the seed cell starts
  double seed_light = 0.5;        // the seed's initial light level
  double seed_nutrient = 0.15;    // the seed's initial nutrient level
  double base_radius = 40.0;      // R_b: a cell's base radius
  // The 2016 rule in both presets: a cell's std::mt19937 is seeded from its birth centre, so
  // every genome meets the same draws while its cells are born at the same places (common
  // random numbers; the paper's figures were made so). `genome` gives each genome its own.
  NoiseKeying noise_keying = NoiseKeying::birth_position;
  std::int64_t noise_seed = 0;  // added to every cell's noise seed; 0 is the 2016 draw
  NoiseSeedScope noise_seed_scope = NoiseSeedScope::every_cell;  // birth_position only
  // Evolution's evaluations take the median survival over this many draws, noise seeds
  // noise_seed .. noise_seed + draws - 1 (a robustness study; 1 = one draw, as in the paper).
  int noise_draws = 1;

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"dt", "time step (SPEC 1)", "time", 1e-6, 1.0}, dt);
    v(ParamInfo{"duration", "the run stops when the clock exceeds it (SPEC 1)", "time", 0, 1e7},
      duration);
    v(ParamInfo{"max_cells", "the run stops as soon as there are more cells (SPEC 1)", "cells", 1,
                1e7},
      max_cells);
    v(ParamInfo{"seed",
                "world seed: nutrient layout and every evaluation's random streams (SPEC 2.2, 8)",
                "", 0, 9.2e18},
      seed);
    v(ParamInfo{"seed_position", "initial centre of the seed cell (SPEC 2.1)", "length", -1e6, 1e6,
                3},
      seed_position);
    v(ParamInfo{"seed_light", "initial light level of the seed (SPEC 2.1)", "energy", 0, 1e6},
      seed_light);
    v(ParamInfo{"seed_nutrient", "initial nutrient level of the seed (SPEC 2.1)", "energy", 0, 1e6},
      seed_nutrient);
    v(ParamInfo{"base_radius", "R_b, a cell's base radius (SPEC 3)", "length", 1, 1e4},
      base_radius);
    v(ParamInfo{"noise_keying",
                "cells' noise: birth_position (the 2016 rule: a std::mt19937 per cell seeded "
                "from its birth centre, shared by all genomes) or genome (independent noise per "
                "genome) (SPEC 8)"},
      noise_keying);
    v(ParamInfo{"noise_seed",
                "added to every cell's noise seed: 0 is the 2016 program's draw, 1, 2, ... "
                "other draws (SPEC 8)",
                "", 0, 4294967295.0},
      noise_seed);
    v(ParamInfo{"noise_seed_scope",
                "birth_position keying: every_cell adds noise_seed to every cell's seed, "
                "seed_cell to the seed cell's alone (daughters keep trunc(x y + z), as the 2016 "
                "program was reseeded for reseeded_outcomes.csv) (SPEC 8)"},
      noise_seed_scope);
    v(ParamInfo{"noise_draws",
                "an evaluation in evolution is the median survival over this many noise draws "
                "(noise seeds noise_seed, noise_seed + 1, ...; descriptors of the median draw, "
                "the lower middle one for an even count); 1: one draw, as in the paper (SPEC 8)",
                "draws", 1, 1000},
      noise_draws);
  }
};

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

// [adhesion]: anchored zero-length spring-dampers (SPEC §3.3).
struct AdhesionParams {
  double bond_strength = 0.005;   // k = A_adh * alpha * bond_strength
  double damping_ratio = 0.01;    // c = ratio * 2 sqrt((m_a + m_b) k)
  double max_bond_length = 5.0;   // beyond it, anchors slide toward each other
  double bond_reach = 1.0;        // anchors move inward when hit - reach < depth
  double min_anchor_depth = 8.0;  // anchors never go deeper than this from the centre
  double real_threshold = 0.1;    // a contact with alpha above it is a "real" adhesion (SPEC 4)

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"bond_strength", "stiffness k = A_adh alpha bond_strength", "", 0, 1e3},
      bond_strength);
    v(ParamInfo{"damping_ratio", "damping c = ratio 2 sqrt((m_a + m_b) k)", "", 0, 1e3},
      damping_ratio);
    v(ParamInfo{"max_bond_length", "bond elongation beyond which anchors slide", "length", 0, 1e4},
      max_bond_length);
    v(ParamInfo{"bond_reach", "anchors move inward when the plane hit - reach < depth", "length", 0,
                1e4},
      bond_reach);
    v(ParamInfo{"min_anchor_depth", "smallest distance of an anchor from its cell's centre",
                "length", 0, 1e4},
      min_anchor_depth);
    v(ParamInfo{"real_threshold", "adhesion coefficient above which a contact is a real adhesion",
                "", 0, 1},
      real_threshold);
  }
};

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

// The Nm2 image projection (SPEC §7).
enum class ImageRule { pca, original_2016 };
inline constexpr EnumNames<ImageRule, 2> enum_names(ImageRule) {
  return {{{"pca", ImageRule::pca}, {"original-2016", ImageRule::original_2016}}};
}

// [descriptors]: the behaviour descriptors Nm0, Nm1, Nm2 (SPEC §7).
struct DescriptorParams {
  std::vector<double> snapshot_times{10.0, 20.0, 50.0, 75.0, 100.0};
  double depth_floor = -1500.0;  // cells below are ignored by depth measurements
  ImageRule image = ImageRule::pca;
  int image_size = 20;         // pixels per side
  double image_width = 540.0;  // world units covered by the image

  template <class V>
  void visit(V& v) {
    v(ParamInfo{"snapshot_times", "times of the 5 Nm1 / Nm2 snapshots", "time", 0, 1e7, 5},
      snapshot_times);
    v(ParamInfo{"depth_floor", "cells below this height are ignored by depth measurements",
                "length", -1e7, 0},
      depth_floor);
    v(ParamInfo{"image", "Nm2 projection: pca (paper) or original-2016"}, image);
    v(ParamInfo{"image_size", "Nm2 image pixels per side", "pixels", 1, 200}, image_size);
    v(ParamInfo{"image_width", "world units covered by an Nm2 image", "length", 1, 1e5},
      image_width);
  }
};

struct WorldParams {
  SimulationParams simulation;
  NutrientParams nutrient;
  LightParams light;
  EnvironmentParams environment;
  MechanicsParams mechanics;
  AdhesionParams adhesion;
  EnergyParams energy;
  GrowthParams growth;
  MorphogenParams morphogen;
  GrnParams grn;
  DescriptorParams descriptors;

  template <class V>
  void visit(V& v) {
    v.section("world", simulation);
    v.section("nutrient", nutrient);
    v.section("light", light);
    v.section("environment", environment);
    v.section("mechanics", mechanics);
    v.section("adhesion", adhesion);
    v.section("energy", energy);
    v.section("growth", growth);
    v.section("morphogen", morphogen);
    v.section("grn", grn);
    v.section("descriptors", descriptors);
  }

  // Consistency checks the per-field ranges cannot express; one message per problem.
  std::vector<std::string> validate() const;

  int input_count() const { return grn.bias_input ? 10 : 9; }
  int max_steps() const;  // the step budget implied by duration and dt
  bool duration_steps_overflow() const;
};

// The preset's world: member defaults with the preset's overrides applied.
WorldParams world_params(Preset preset);

}  // namespace benthic
