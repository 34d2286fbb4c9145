// A uniform grid over the cells' centres, rebuilt by counting sort every step (no hash maps):
// with a bucket size of at least the largest contact distance, every pair of cells closer than
// that lies in the same or adjacent buckets.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "engine/core/vec.hpp"

namespace benthic {

class UniformGrid {
 public:
  // Buckets of side >= `min_bucket` covering every position.
  void rebuild(std::span<const Vec3> positions, double min_bucket);

  // Calls visit(i, j) once for every pair i < j of cells in the same or adjacent buckets.
  template <class F>
  void for_each_nearby_pair(F&& visit) const;

  // Calls visit(j) for every cell j in the buckets that lie within `reach` of `p` along every
  // axis (p itself included when it is a cell's position): every cell closer to p than reach.
  // Buckets smaller than reach make that box tighter than the 27 buckets around p.
  template <class F>
  void for_each_within(const Vec3& p, double reach, F&& visit) const;

 private:
  std::array<std::int64_t, 3> coordinates_of(const Vec3& p) const;
  std::size_t bucket_of(const Vec3& p) const;
  Vec3 origin_ = Vec3::Zero();
  double inverse_size_ = 1;
  std::array<std::int64_t, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> bucket_;  // per cell
  std::vector<std::uint32_t> start_;   // per bucket + 1: offsets into sorted_
  std::vector<std::uint32_t> sorted_;  // cell indices, grouped by bucket
};

template <class F>
void UniformGrid::for_each_nearby_pair(F&& visit) const {
  const std::int64_t nx = dims_[0], ny = dims_[1], nz = dims_[2];
  for (std::int64_t z = 0; z < nz; ++z)
    for (std::int64_t y = 0; y < ny; ++y)
      for (std::int64_t x = 0; x < nx; ++x) {
        const std::int64_t home = (z * ny + y) * nx + x;
        const std::uint32_t hb = start_[home], he = start_[home + 1];
        if (hb == he) continue;
        // The home bucket with itself, then the 13 neighbours of a half shell, so that every
        // adjacent pair of buckets is visited once.
        for (std::uint32_t p = hb; p < he; ++p)
          for (std::uint32_t q = p + 1; q < he; ++q) {
            const std::uint32_t i = sorted_[p], j = sorted_[q];
            i < j ? visit(i, j) : visit(j, i);
          }
        static constexpr std::array<std::array<int, 3>, 13> kHalfShell{{{1, 0, 0},
                                                                        {-1, 1, 0},
                                                                        {0, 1, 0},
                                                                        {1, 1, 0},
                                                                        {-1, -1, 1},
                                                                        {0, -1, 1},
                                                                        {1, -1, 1},
                                                                        {-1, 0, 1},
                                                                        {0, 0, 1},
                                                                        {1, 0, 1},
                                                                        {-1, 1, 1},
                                                                        {0, 1, 1},
                                                                        {1, 1, 1}}};
        for (const auto& o : kHalfShell) {
          const std::int64_t ox = x + o[0], oy = y + o[1], oz = z + o[2];
          if (ox < 0 || oy < 0 || oz < 0 || ox >= nx || oy >= ny || oz >= nz) continue;
          const std::int64_t other = (oz * ny + oy) * nx + ox;
          const std::uint32_t ob = start_[other], oe = start_[other + 1];
          for (std::uint32_t p = hb; p < he; ++p)
            for (std::uint32_t q = ob; q < oe; ++q) {
              const std::uint32_t i = sorted_[p], j = sorted_[q];
              i < j ? visit(i, j) : visit(j, i);
            }
        }
      }
}

template <class F>
void UniformGrid::for_each_within(const Vec3& p, double reach, F&& visit) const {
  // Rounding is monotonic: a cell within reach along an axis has a coordinate between those of
  // p - reach and p + reach.
  const std::array<std::int64_t, 3> lo = coordinates_of(p - Vec3::Constant(reach));
  const std::array<std::int64_t, 3> hi = coordinates_of(p + Vec3::Constant(reach));
  const std::int64_t nx = dims_[0], ny = dims_[1];
  // Plain pointers: whatever visit writes, the compiler then need not reload them.
  const std::uint32_t* const start = start_.data();
  const std::uint32_t* const sorted = sorted_.data();
  for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
    for (std::int64_t y = lo[1]; y <= hi[1]; ++y) {
      // The buckets along x are consecutive in sorted_.
      const std::int64_t row = (z * ny + y) * nx;
      for (std::uint32_t q = start[row + lo[0]], e = start[row + hi[0] + 1]; q < e; ++q)
        visit(sorted[q]);
    }
}

}  // namespace benthic
