#include "engine/world/grn_coupling.hpp"

#include <cmath>

namespace benthic {

double pressure_input(double pressure) {
  const double sign = pressure > 0 ? 1.0 : (pressure < 0 ? -1.0 : 0.0);
  return 0.5 + sign * 0.5 * (1.0 - std::exp(-std::abs(100.0 * pressure)));
}

double age_input(double age) {
  return 0.05 * age / (0.05 * age + 1.0);
}

void write_inputs(const GrnNetwork& network, const GrnInputs& in, double* c) {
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

MorphogenLevels emission_from_outputs(const GrnNetwork& network, const double* c) {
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
