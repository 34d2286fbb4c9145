// Squared Euclidean distances between behaviour descriptors, as novelty search compares them.
// Four independent sums in a fixed order, (s0 + s1) + (s2 + s3): faster than one chain, and the
// same bits everywhere.
#pragma once

#include <cstddef>
#include <limits>

namespace benthic {

// The squared distance, or +infinity as soon as a partial sum proves it larger than `bound`.
// Exact: each sum only adds squares (never negative), and IEEE addition is monotonic in each
// argument, so the final value is at least any partial one; a distance that is returned is the
// unbounded one to the bit. The check runs every 64 values, so short descriptors (Nm0, Nm1) are
// never cut; Nm2's 2,000 values mostly are, once a member has k close neighbours.
inline double squared_distance_within(const double* a, const double* b, std::size_t n,
                                      double bound) {
  constexpr std::size_t kCheckEvery = 64;
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t i = 0;
  for (std::size_t next_check = kCheckEvery; i + 4 <= n; i += 4) {
    const double d0 = a[i] - b[i], d1 = a[i + 1] - b[i + 1], d2 = a[i + 2] - b[i + 2],
                 d3 = a[i + 3] - b[i + 3];
    s0 += d0 * d0;
    s1 += d1 * d1;
    s2 += d2 * d2;
    s3 += d3 * d3;
    if (i + 4 == next_check) {
      if ((s0 + s1) + (s2 + s3) > bound) return std::numeric_limits<double>::infinity();
      next_check += kCheckEvery;
    }
  }
  for (; i < n; ++i) {
    const double d = a[i] - b[i];
    s0 += d * d;
  }
  return (s0 + s1) + (s2 + s3);
}

inline double squared_distance(const double* a, const double* b, std::size_t n) {
  return squared_distance_within(a, b, n, std::numeric_limits<double>::infinity());
}

}  // namespace benthic
