#include "engine/world/light.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace benthic {
namespace {

constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();
// Column indices beyond this are treated as "covers nothing": no cell gets that far, and it keeps
// the integer arithmetic below far from overflow.
constexpr double kMaxColumn = 0x1.0p40;

// The dense buffer is used while the bounding box of the lit cells' columns is at most this many
// times the number of (cell, column) claims, or small anyway; otherwise claims are sorted.
constexpr double kDenseAreaPerClaim = 8.0;
constexpr double kDenseAreaAlways = 4096.0;

// Sorted claims: column, then highest first, then earliest cell first.
bool claim_before(const LightScratch::Claim& a, const LightScratch::Claim& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.z != b.z) return a.z < b.z;
  if (a.height != b.height) return a.height > b.height;
  return a.cell < b.cell;
}

// The columns claimed by the lit cells: their number and bounding box.
struct Coverage {
  double claims = 0.0;
  std::int64_t min_x = 0, max_x = 0, min_z = 0, max_z = 0;
};

// Fills scratch.footprints with the lit cells' column ranges, in creation order.
Coverage collect_footprints(const LightParams& params, std::span<const Vec3> positions,
                            std::span<const double> radii, LightScratch& scratch) {
  scratch.footprints.clear();
  Coverage coverage;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    if (!(p.y() > params.lit_above)) continue;
    const double r = radii[i];
    const double x0 = std::floor((p.x() - r) / params.column);
    const double x1 = std::ceil((p.x() + r) / params.column);
    const double z0 = std::floor((p.z() - r) / params.column);
    const double z1 = std::ceil((p.z() + r) / params.column);
    const bool representable = std::abs(x0) < kMaxColumn && std::abs(x1) < kMaxColumn &&
                               std::abs(z0) < kMaxColumn && std::abs(z1) < kMaxColumn;
    if (!representable || !(x1 > x0) || !(z1 > z0)) continue;
    const LightScratch::Footprint f{static_cast<std::int64_t>(x0), static_cast<std::int64_t>(x1),
                                    static_cast<std::int64_t>(z0), static_cast<std::int64_t>(z1),
                                    static_cast<std::uint32_t>(i)};
    const bool first = scratch.footprints.empty();
    coverage.min_x = first ? f.x0 : std::min(coverage.min_x, f.x0);
    coverage.max_x = first ? f.x1 : std::max(coverage.max_x, f.x1);
    coverage.min_z = first ? f.z0 : std::min(coverage.min_z, f.z0);
    coverage.max_z = first ? f.z1 : std::max(coverage.max_z, f.z1);
    coverage.claims += (x1 - x0) * (z1 - z0);
    scratch.footprints.push_back(f);
  }
  return coverage;
}

// What a cell highest in at least one column senses.
double sunlight_at(const LightParams& params, double height) {
  return std::max(0.0, params.intensity * std::min(1.0, height / params.full_height));
}

void shade_dense(const LightParams& params, std::span<const Vec3> positions,
                 std::span<double> sensed, const Coverage& coverage, LightScratch& scratch) {
  const std::int64_t min_x = coverage.min_x, min_z = coverage.min_z;
  const std::int64_t width = coverage.max_z - min_z;
  const auto columns = static_cast<std::size_t>((coverage.max_x - min_x) * width);
  scratch.owners.assign(columns, kNoCell);
  // The owner's height beside its index, so that the depth test needs no lookup of the owner's
  // position; -inf where there is none (every footprint's height is finite, above lit_above).
  scratch.owner_height.assign(columns, -std::numeric_limits<double>::infinity());
  std::uint32_t* owners = scratch.owners.data();
  double* heights = scratch.owner_height.data();
  for (const auto& f : scratch.footprints) {
    const double height = positions[f.cell].y();
    for (std::int64_t x = f.x0; x < f.x1; ++x) {
      const std::int64_t row = (x - min_x) * width;
      for (std::int64_t z = row + f.z0 - min_z; z < row + f.z1 - min_z; ++z) {
        if (heights[z] < height) {
          owners[z] = f.cell;
          heights[z] = height;
        }
      }
    }
  }
  for (const auto& f : scratch.footprints) {
    bool owns = false;
    for (std::int64_t x = f.x0; x < f.x1 && !owns; ++x) {
      const std::uint32_t* row = owners + (x - min_x) * width;
      for (std::int64_t z = f.z0 - min_z; z < f.z1 - min_z && !owns; ++z) owns = row[z] == f.cell;
    }
    if (owns) sensed[f.cell] = sunlight_at(params, positions[f.cell].y());
  }
}

void shade_sparse(const LightParams& params, std::span<const Vec3> positions,
                  std::span<double> sensed, LightScratch& scratch) {
  scratch.claims.clear();
  for (const auto& f : scratch.footprints)
    for (std::int64_t x = f.x0; x < f.x1; ++x)
      for (std::int64_t z = f.z0; z < f.z1; ++z)
        scratch.claims.push_back({x, z, positions[f.cell].y(), f.cell});
  std::sort(scratch.claims.begin(), scratch.claims.end(), claim_before);
  for (std::size_t i = 0; i < scratch.claims.size(); ++i) {
    const auto& c = scratch.claims[i];
    const bool first_of_column =
        i == 0 || scratch.claims[i - 1].x != c.x || scratch.claims[i - 1].z != c.z;
    if (first_of_column) sensed[c.cell] = sunlight_at(params, c.height);
  }
}

}  // namespace

void sense_light(const LightParams& params, std::span<const Vec3> positions,
                 std::span<const double> radii, std::span<double> sensed, LightScratch& scratch) {
  std::fill(sensed.begin(), sensed.begin() + static_cast<std::ptrdiff_t>(positions.size()), 0.0);
  const Coverage coverage = collect_footprints(params, positions, radii, scratch);
  if (scratch.footprints.empty()) return;
  const double area = static_cast<double>(coverage.max_x - coverage.min_x) *
                      static_cast<double>(coverage.max_z - coverage.min_z);
  if (area <= std::max(kDenseAreaAlways, kDenseAreaPerClaim * coverage.claims))
    shade_dense(params, positions, sensed, coverage, scratch);
  else
    shade_sparse(params, positions, sensed, scratch);
}

}  // namespace benthic
