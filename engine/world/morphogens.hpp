// Morphogens (SPEC.md §5.5): three signals emitted by cells and sensed everywhere as
//     I_m(P) = sum over emitters of E_m / (d^2 / s_m + 1),
// a cell's own emission included. Emitters are rebuilt every step from the cells' emissions:
// `exact` makes every cell an emitter; `binned` (2016) bins cells by floor(centre / bin_size)
// into cubes and makes each occupied cube one emitter at the centroid of its cells with their
// mean emission. Gradients are central differences at +-gradient_step along x, y, z, normalised
// (the zero vector when all differences are 0).
//
// Every sum runs over every emitter: O(cells refreshed x emitters), vectorised. A Barnes-Hut
// octree was tried and dropped: the kernel's length sqrt(s_m) ~ 100-141 is comparable to the cell
// spacing, so at 1e-3 accuracy it lumps only a few cells per node and was slower than the exact
// sum for every organism up to 16000 cells.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "engine/core/vec.hpp"
#include "engine/core/world_params.hpp"

namespace benthic {

inline constexpr int kMorphogens = 3;
using MorphogenLevels = std::array<double, kMorphogens>;  // one value per morphogen
using MorphogenGradients = std::array<Vec3, kMorphogens>;

// Emitters as structure of arrays. Emitters whose three emissions are all 0 are left out (they
// add exactly nothing).
struct MorphogenEmitters {
  std::vector<double> x, y, z;
  std::array<std::vector<double>, kMorphogens> emission;

  std::size_t size() const { return x.size(); }
  void clear();
  void push(const Vec3& position, const MorphogenLevels& emission);
};

// Every cell is an emitter, in creation order.
void build_exact_emitters(std::span<const Vec3> positions,
                          std::span<const MorphogenLevels> emissions, MorphogenEmitters& out);

// One emitter per occupied cube of side bin_size, in increasing order of the cube's (x, y, z)
// index; cube indices are clamped to +-2^20 (84 million units at the default size), so cells
// beyond that share the border cubes. `keys` is reusable scratch.
void build_binned_emitters(double bin_size, std::span<const Vec3> positions,
                           std::span<const MorphogenLevels> emissions, MorphogenEmitters& out,
                           std::vector<std::pair<std::uint64_t, std::uint32_t>>& keys);

class MorphogenField {
 public:
  explicit MorphogenField(const MorphogenParams& params);

  // Step 4 of SPEC §5.1: emitters from each cell's emission (set in the previous behaviour
  // phase). Reuses its buffers: no allocation once the organism stops growing.
  void rebuild(std::span<const Vec3> positions, std::span<const MorphogenLevels> emissions);

  const MorphogenEmitters& emitters() const { return emitters_; }
  MorphogenLevels intensity(const Vec3& point) const;
  MorphogenGradients gradients(const Vec3& point) const;

  // For each index c in `cells`: sensed[c] = intensity(positions[c]) (the cells whose morphogen
  // timer is due; the others keep their last values).
  void refresh(std::span<const Vec3> positions, std::span<const std::size_t> cells,
               std::span<MorphogenLevels> sensed) const;
  // The same, and gradients[c] = gradients(positions[c]).
  void refresh(std::span<const Vec3> positions, std::span<const std::size_t> cells,
               std::span<MorphogenLevels> sensed, std::span<MorphogenGradients> gradients) const;

 private:
  // out[k] = the intensities at points[k], summed over every emitter.
  template <int kPoints>
  void sum(const std::array<Vec3, kPoints>& points,
           std::array<MorphogenLevels, kPoints>& out) const;

  MorphogenLevels inverse_spreading_;  // A_m = 1 / s_m
  double gradient_step_;
  MorphogenSources sources_;
  double bin_size_;
  MorphogenEmitters emitters_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> bin_keys_;
};

}  // namespace benthic
