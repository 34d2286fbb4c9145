// How a cell talks to its GRN (SPEC.md §5.3): what it writes into the input proteins before a
// GRN step, and how it reads the output proteins after it.
#pragma once

#include <Eigen/Core>

#include "engine/grn/network.hpp"
#include "engine/world/morphogens.hpp"

namespace benthic {

struct GrnInputs {
  MorphogenLevels morphogen{0, 0, 0};  // c_0, c_1, c_2
  double nutrient = 0;                 // n
  double light = 0;                    // l
  double sensed_nutrient = 0;          // c_n
  double sensed_light = 0;             // c_l
  double age = 0;                      // raw age; the input is 0.05 age / (0.05 age + 1)
  double pressure = 0;                 // raw pressure P; the input is squashed into (0, 1)
};

// The pressure input p = 0.5 + sign(P) 0.5 (1 - exp(-|100 P|)).
double pressure_input(double pressure);

// Defined here, inline (as the two below): every cell calls them at every step, and the calls
// (with the inputs passed through memory) were measured to cost about 0.7 % of a small organism's
// step.

// The age input t = 0.05 age / (0.05 age + 1).
inline double age_input(double age) {
  return 0.05 * age / (0.05 * age + 1.0);
}

inline void write_inputs(const GrnNetwork& network, const GrnInputs& in, double* c) {
  c[network.input_row(Input::c0)] = in.morphogen[0];
  c[network.input_row(Input::c1)] = in.morphogen[1];
  c[network.input_row(Input::c2)] = in.morphogen[2];
  c[network.input_row(Input::n)] = in.nutrient;
  c[network.input_row(Input::l)] = in.light;
  c[network.input_row(Input::cn)] = in.sensed_nutrient;
  c[network.input_row(Input::cl)] = in.sensed_light;
  c[network.input_row(Input::t)] = age_input(in.age);
  c[network.input_row(Input::p)] = pressure_input(in.pressure);
  if (network.input_count() > static_cast<int>(Input::bias))
    c[network.input_row(Input::bias)] = 1.0;
}

inline double output(const GrnNetwork& network, const double* concentrations, Output o) {
  return concentrations[network.output_row(o)];
}

// The emission of morphogen i: o_i / (o_i + o_N) when both are positive, else 0 (SPEC 5.5).
inline MorphogenLevels emission_from_outputs(const GrnNetwork& network, const double* c) {
  const double normalisation = output(network, c, Output::oN);
  const Output production[kMorphogens] = {Output::o0, Output::o1, Output::o2};
  MorphogenLevels m{0, 0, 0};
  for (int i = 0; i < kMorphogens; ++i) {
    const double o = output(network, c, production[i]);
    if (o > 0 && normalisation > 0) m[i] = o / (o + normalisation);
  }
  return m;
}

}  // namespace benthic
