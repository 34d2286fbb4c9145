#include "engine/world/grn_coupling.hpp"

#include <cmath>

namespace benthic {

double pressure_input(double pressure) {
  // A cell without contacts has no pressure: 0.5 exactly, as the formula gives, without exp.
  if (pressure == 0) return 0.5;
  const double sign = pressure > 0 ? 1.0 : (pressure < 0 ? -1.0 : 0.0);
  return 0.5 + sign * 0.5 * (1.0 - std::exp(-std::abs(100.0 * pressure)));
}

}  // namespace benthic
