// The pieces of text with which `simulate` and `replay` print an evaluation's results.
#pragma once

#include <string>

#include "engine/world/descriptors.hpp"

namespace benthic {

// `value` with `decimals` digits after the point ("%.*f").
std::string fixed(double value, int decimals);

// "survival 41.6733, max cells 1, lowest centre / 40 -0.750": Nm0's values by name.
std::string nm0_text(const Descriptors& measured);

}  // namespace benthic
