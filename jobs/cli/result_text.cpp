#include "jobs/cli/result_text.hpp"

#include <cstdio>
#include <sstream>

namespace benthic {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string nm0_text(const Descriptors& measured) {
  std::ostringstream text;
  text << "survival " << fixed(measured.nm0[kNm0Survival], 4) << ", max cells "
       << measured.nm0[kNm0MaxCells] << ", lowest centre / 40 "
       << fixed(measured.nm0[kNm0LowestCentre], 3);
  return text.str();
}

}  // namespace benthic
