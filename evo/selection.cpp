#include "evo/selection.hpp"

#include <cmath>
#include <stdexcept>

namespace benthic {
namespace {

bool beats(double value, std::size_t index, double best_value, std::size_t best_index) {
  if (std::isnan(value)) return false;
  if (std::isnan(best_value) || value > best_value) return true;
  return value == best_value && index < best_index;
}

}  // namespace

std::size_t tournament(std::span<const double> objective, int size, RandomStream& rng) {
  if (objective.empty()) throw std::invalid_argument("tournament over an empty population");
  if (size < 1) throw std::invalid_argument("tournament size must be at least 1");
  std::size_t best = rng.below(objective.size());
  for (int i = 1; i < size; ++i) {
    const std::size_t contestant = rng.below(objective.size());
    if (beats(objective[contestant], contestant, objective[best], best)) best = contestant;
  }
  return best;
}

}  // namespace benthic
