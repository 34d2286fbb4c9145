#include "evo/selection.hpp"

#include <cmath>
#include <stdexcept>

namespace benthic {
namespace {

// A later contestant replaces the one held only when strictly better (the 2016 rule, SPEC 8):
// among equals the first drawn wins, which is uniform among them.
bool beats(double value, double best_value) {
  if (std::isnan(value)) return false;
  return std::isnan(best_value) || value > best_value;
}

}  // namespace

std::size_t tournament(std::span<const double> objective, int size, RandomStream& rng) {
  if (objective.empty()) throw std::invalid_argument("tournament over an empty population");
  if (size < 1) throw std::invalid_argument("tournament size must be at least 1");
  std::size_t best = rng.below(objective.size());
  for (int i = 1; i < size; ++i) {
    const std::size_t contestant = rng.below(objective.size());
    if (beats(objective[contestant], objective[best])) best = contestant;
  }
  return best;
}

}  // namespace benthic
