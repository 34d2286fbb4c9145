#include "engine/mechanics/uniform_grid.hpp"

#include <algorithm>
#include <cmath>

namespace benthic {

void UniformGrid::rebuild(std::span<const Vec3> positions, double min_bucket) {
  const std::size_t n = positions.size();
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (n > 0) lo = hi = positions[0];
  for (const Vec3& p : positions) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  // A scattered organism would need a huge dense grid: grow the buckets until there are at most
  // a few per cell (results do not depend on the bucket size).
  double size = std::max(min_bucket, 1e-6);
  for (;;) {
    std::int64_t total = 1;
    for (int k = 0; k < 3; ++k) {
      dims_[k] = static_cast<std::int64_t>(std::floor((hi[k] - lo[k]) / size)) + 1;
      total *= dims_[k];
    }
    if (total <= static_cast<std::int64_t>(8 * n + 64)) break;
    size *= 2;
  }
  origin_ = lo;
  inverse_size_ = 1.0 / size;
  const std::size_t buckets = static_cast<std::size_t>(dims_[0] * dims_[1] * dims_[2]);
  start_.assign(buckets + 1, 0);
  bucket_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    bucket_[i] = static_cast<std::uint32_t>(bucket_of(positions[i]));
    ++start_[bucket_[i] + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
  sorted_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[bucket_[i]]++] = static_cast<std::uint32_t>(i);
}

std::array<std::int64_t, 3> UniformGrid::coordinates_of(const Vec3& p) const {
  std::array<std::int64_t, 3> c{};
  for (int k = 0; k < 3; ++k)
    c[k] = std::clamp<std::int64_t>(
        static_cast<std::int64_t>(std::floor((p[k] - origin_[k]) * inverse_size_)), 0,
        dims_[k] - 1);
  return c;
}

std::size_t UniformGrid::bucket_of(const Vec3& p) const {
  const std::array<std::int64_t, 3> c = coordinates_of(p);
  return static_cast<std::size_t>((c[2] * dims_[1] + c[1]) * dims_[0] + c[0]);
}

}  // namespace benthic
