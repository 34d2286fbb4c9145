// The statistics row of one generation of a run: what the console prints and what the store
// writes, computed once from the same population (DESIGN.md, "Logs are data").
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "evo/individual.hpp"

namespace benthic {

struct GenerationStats {
  int generation = 0;
  double best = 0, q1 = 0, median = 0, q3 = 0, mean = 0;  // of the survival time
  std::size_t archive_size = 0;                           // after this generation's insertions
  std::size_t archive_added = 0;
  std::size_t evaluated = 0;  // simulated this generation
  std::size_t reused = 0;     // results taken from an identical parent
  std::size_t failed = 0;
  double evaluation_seconds = 0;  // sum of the simulations' wall times
  friend bool operator==(const GenerationStats&, const GenerationStats&) = default;
};

// Quartiles by linear interpolation between order statistics (numpy's default).
double quantile(std::span<const double> sorted, double q);

GenerationStats generation_stats(int generation, std::span<const Individual> population,
                                 std::size_t archive_size, std::size_t archive_added);

}  // namespace benthic
