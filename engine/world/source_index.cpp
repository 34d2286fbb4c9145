#include "engine/world/source_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/same_bits.hpp"

namespace benthic {

namespace {

// Buckets per axis at the most: beyond, buckets grow (an index over a huge field stays small).
constexpr std::int64_t kMaxBuckets = 64;

// floor(v) clamped to [0, n] (NaN: 0), converted only once in range.
std::int64_t bucket_coordinate(double v, std::int64_t n) {
  if (!(v > 0)) return 0;
  return static_cast<std::int64_t>(std::min(std::floor(v), static_cast<double>(n)));
}

}  // namespace

void SourceIndex::build(std::span<const NutrientSource> sources, double near_reach,
                        std::span<const double> reach2, const SourceIndex* same_places) {
  // A copy is what place() would compute (the buckets depend on nothing else), and set_reach
  // below sets every source's far bit either way.
  if (same_places != nullptr && same_places != this && same_places->placed_as(sources, near_reach))
    *this = *same_places;
  else
    place(sources, near_reach);
  for (std::uint32_t k = 0; k < sources.size(); ++k) set_reach(k, reach2[k]);
}

bool SourceIndex::placed_as(std::span<const NutrientSource> sources, double near_reach) const {
  if (!same_bits(placed_near_reach_, near_reach) || placed_xz_.size() != 2 * sources.size())
    return false;
  for (std::size_t k = 0; k < sources.size(); ++k)
    if (!same_bits(placed_xz_[2 * k], sources[k].position.x()) ||
        !same_bits(placed_xz_[2 * k + 1], sources[k].position.z()))
      return false;
  return true;
}

void SourceIndex::place(std::span<const NutrientSource> sources, double near_reach) {
  placed_near_reach_ = near_reach;
  placed_xz_.resize(2 * sources.size());
  for (std::size_t k = 0; k < sources.size(); ++k) {
    placed_xz_[2 * k] = sources[k].position.x();
    placed_xz_[2 * k + 1] = sources[k].position.z();
  }
  words_ = (sources.size() + 63) / 64;
  near_reach2_ = near_reach * near_reach;
  double min_x = 0, max_x = 0, min_z = 0, max_z = 0;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const Vec3& p = sources[k].position;
    min_x = k == 0 ? p.x() : std::min(min_x, p.x());
    max_x = k == 0 ? p.x() : std::max(max_x, p.x());
    min_z = k == 0 ? p.z() : std::min(min_z, p.z());
    max_z = k == 0 ? p.z() : std::max(max_z, p.z());
  }
  // The grid covers the sources and near_reach around them, in buckets of a quarter of it.
  const double extent = std::max(max_x - min_x, max_z - min_z) + 2.0 * near_reach;
  const bool usable = std::isfinite(extent) && near_reach > 0 && !sources.empty();
  const double side = usable ? std::max(near_reach / 4.0, extent / kMaxBuckets) : 1.0;
  origin_x_ = usable ? min_x - near_reach : 0.0;
  origin_z_ = usable ? min_z - near_reach : 0.0;
  inverse_side_ = 1.0 / side;
  nx_ =
      usable ? static_cast<std::int64_t>((max_x + near_reach - origin_x_) * inverse_side_) + 1 : 1;
  nz_ =
      usable ? static_cast<std::int64_t>((max_z + near_reach - origin_z_) * inverse_side_) + 1 : 1;
  bucket_.assign(static_cast<std::size_t>(nx_ * nz_) * words_, 0);
  far_.assign(words_, 0);
  for (std::size_t k = 0; k < sources.size(); ++k) far_[k / 64] |= std::uint64_t{1} << (k % 64);
  gathered_.assign(words_, 0);
  homeless_.assign(words_, 0);
  if (!usable) {
    near_reach2_ = -std::numeric_limits<double>::infinity();  // every source stays far
    return;
  }
  // Each source goes into every bucket that a point within near_reach of it (in x and z) may
  // lie in, with a hundredth of a bucket for rounding: a box then needs only the buckets it
  // overlaps. A box beyond the grid is farther than near_reach from every source; clamping it
  // to the border buckets only adds sources.
  constexpr double kMargin = 0.01;
  // Plain locals: the buckets are 64-bit integers, as the sizes are, so that writing them would
  // otherwise make the compiler reload every size after every write.
  std::uint64_t* const bucket = bucket_.data();
  const std::size_t words = words_;
  const std::int64_t nx = nx_;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const Vec3& p = sources[k].position;
    const std::int64_t x0 =
        bucket_coordinate((p.x() - near_reach - origin_x_) * inverse_side_ - kMargin, nx_ - 1);
    const std::int64_t x1 =
        bucket_coordinate((p.x() + near_reach - origin_x_) * inverse_side_ + kMargin, nx_ - 1);
    const std::int64_t z0 =
        bucket_coordinate((p.z() - near_reach - origin_z_) * inverse_side_ - kMargin, nz_ - 1);
    const std::int64_t z1 =
        bucket_coordinate((p.z() + near_reach - origin_z_) * inverse_side_ + kMargin, nz_ - 1);
    // A position that is not finite has no place: such a source is visited for every box.
    if (!(std::isfinite(p.x()) && std::isfinite(p.z()))) {
      homeless_[k / 64] |= std::uint64_t{1} << (k % 64);
      continue;
    }
    const std::uint64_t bit = std::uint64_t{1} << (k % 64);
    for (std::int64_t bz = z0; bz <= z1; ++bz) {
      std::uint64_t* word = bucket + static_cast<std::size_t>(bz * nx + x0) * words + k / 64;
      for (std::int64_t bx = x0; bx <= x1; ++bx, word += words) *word |= bit;
    }
  }
}

void SourceIndex::gather(const Vec3& lo, const Vec3& hi) {
  for (std::size_t w = 0; w < words_; ++w) gathered_[w] = far_[w] | homeless_[w];
  // The buckets the box overlaps, with a hundredth of a bucket for rounding. A box that is not
  // finite takes every source.
  constexpr double kMargin = 0.01;
  const double x0 = (lo.x() - origin_x_) * inverse_side_ - kMargin;
  const double x1 = (hi.x() - origin_x_) * inverse_side_ + kMargin;
  const double z0 = (lo.z() - origin_z_) * inverse_side_ - kMargin;
  const double z1 = (hi.z() - origin_z_) * inverse_side_ + kMargin;
  if (!(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(z0) && std::isfinite(z1))) {
    for (std::size_t b = 0; b < static_cast<std::size_t>(nx_ * nz_); ++b)
      for (std::size_t w = 0; w < words_; ++w) gathered_[w] |= bucket_[b * words_ + w];
    return;
  }
  const std::int64_t bx0 = bucket_coordinate(x0, nx_ - 1), bx1 = bucket_coordinate(x1, nx_ - 1);
  const std::int64_t bz0 = bucket_coordinate(z0, nz_ - 1), bz1 = bucket_coordinate(z1, nz_ - 1);
  for (std::int64_t bz = bz0; bz <= bz1; ++bz)
    for (std::int64_t bx = bx0; bx <= bx1; ++bx) {
      const std::uint64_t* set = bucket_.data() + static_cast<std::size_t>(bz * nx_ + bx) * words_;
      for (std::size_t w = 0; w < words_; ++w) gathered_[w] |= set[w];
    }
}

}  // namespace benthic
