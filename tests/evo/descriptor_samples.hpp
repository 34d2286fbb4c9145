// Sample behaviour descriptors for novelty's tests and benchmark.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/core/random.hpp"

namespace benthic {

// Nm2-like descriptors: 5 images of 20 x 20 pixels holding a disc of cells (pixel values 0-3),
// the discs of a few shapes that recur, so that many members have near and equal neighbours.
inline std::vector<std::vector<double>> image_descriptors(std::size_t count, std::uint64_t seed) {
  RandomStream rng(seed, Purpose::test);
  std::vector<std::vector<double>> d(count, std::vector<double>(2000, 0.0));
  for (auto& row : d) {
    const int shape = static_cast<int>(rng.uniform(0.0, 4.0));
    for (int image = 0; image < 5; ++image) {
      const double radius = 1.0 + shape + image * 0.7 * (shape % 2);
      for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
          const double r = std::hypot(x - 9.5, y - 9.5);
          if (r <= radius) row[image * 400 + y * 20 + x] = r < radius / 2 ? 2.0 : 1.0;
        }
      if (rng.uniform(0.0, 1.0) < 0.5)
        row[image * 400 + static_cast<int>(rng.uniform(0.0, 400.0))] += 1.0;
    }
  }
  return d;
}

}  // namespace benthic
