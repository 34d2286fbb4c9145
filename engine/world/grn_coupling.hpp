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
// The age input t = 0.05 age / (0.05 age + 1).
double age_input(double age);

void write_inputs(const GrnNetwork& network, const GrnInputs& in, double* concentrations);

inline double output(const GrnNetwork& network, const double* concentrations, Output o) {
  return concentrations[network.output_row(o)];
}

// The emission of morphogen i: o_i / (o_i + o_N) when both are positive, else 0 (SPEC 5.5).
MorphogenLevels emission_from_outputs(const GrnNetwork& network, const double* concentrations);

}  // namespace benthic
