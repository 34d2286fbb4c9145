// Thrown when the physical state stops being finite, so that a bad genome's evaluation is
// reported as failed instead of continuing silently with NaNs.
#pragma once

#include <stdexcept>
#include <string>

namespace benthic {

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace benthic
