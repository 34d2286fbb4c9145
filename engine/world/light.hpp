// Light from above with shadows (SPEC.md §2.3): a depth buffer over square columns in (x, z).
//
// Only cells whose centre is above lit_above take part. Such a cell covers the columns
// floor((x - R_d) / c) .. ceil((x + R_d) / c) - 1 in x, likewise in z (c the column width); each
// column keeps its highest cell, ties going to the earlier in creation order. A cell highest in
// at least one column senses intensity * min(1, y / full_height) (never below 0); every other
// cell senses 0.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/core/vec.hpp"
#include "engine/core/world_params.hpp"

namespace benthic {

// Reusable buffers of `sense_light`: after the first calls it allocates nothing.
struct LightScratch {
  struct Footprint {  // the columns [x0, x1) x [z0, z1) of one lit cell
    std::int64_t x0, x1, z0, z1;
    std::uint32_t cell;
  };
  struct Claim {  // one (column, cell) pair of the sparse path
    std::int64_t x, z;
    double height;
    std::uint32_t cell;
  };
  std::vector<Footprint> footprints;
  std::vector<std::uint32_t> owners;  // dense path: the highest cell of each column, or none
  std::vector<double> owner_height;   // dense path: its height (-inf for none)
  std::vector<Claim> claims;          // sparse path
};

// sensed[i] = the light sensed by the cell at positions[i] with dynamic radius radii[i].
void sense_light(const LightParams& params, std::span<const Vec3> positions,
                 std::span<const double> radii, std::span<double> sensed, LightScratch& scratch);

}  // namespace benthic
