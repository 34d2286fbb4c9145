#include "evo/generation_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace benthic {

double quantile(std::span<const double> sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

GenerationStats generation_stats(int generation, std::span<const Individual> population,
                                 std::size_t archive_size, std::size_t archive_added) {
  GenerationStats s;
  s.generation = generation;
  s.archive_size = archive_size;
  s.archive_added = archive_added;
  std::vector<double> survival;
  survival.reserve(population.size());
  for (const Individual& ind : population) {
    survival.push_back(ind.evaluation.survival);
    if (ind.needs_evaluation) {
      ++s.evaluated;
      s.evaluation_seconds += ind.evaluation.seconds;
    } else {
      ++s.reused;
    }
    s.failed += ind.evaluation.failed;
  }
  std::sort(survival.begin(), survival.end());
  if (!survival.empty()) {
    s.best = survival.back();
    s.q1 = quantile(survival, 0.25);
    s.median = quantile(survival, 0.5);
    s.q3 = quantile(survival, 0.75);
    s.mean = std::accumulate(survival.begin(), survival.end(), 0.0) /
             static_cast<double>(survival.size());
  }
  return s;
}

}  // namespace benthic
