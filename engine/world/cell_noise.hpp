// A cell's own source of random numbers: its growth noise and its random division axes
// (SPEC.md §5.2, §8). Two rules, chosen by `world.noise_keying`:
//  - birth_position (the 2016 program's, both presets' default): a std::mt19937 seeded from the
//    cell's birth centre, trunc(x y + z) + noise_seed (the seed cell: noise_seed; with
//    world.noise_seed_scope = seed_cell the daughters' seeds omit noise_seed), drawn through
//    std::normal_distribution as libstdc++ computes it. Every genome whose cells are born at the
//    same places meets the same draws: common random numbers across a population.
//  - genome: a RandomStream keyed by (world seed, genome hash, cell id, noise seed), independent
//    for every genome.
#pragma once

#include <cstdint>
#include <random>

#include "engine/core/ids.hpp"
#include "engine/core/libstdcxx_normal.hpp"
#include "engine/core/random.hpp"
#include "engine/core/vec.hpp"
#include "engine/core/world_params.hpp"

namespace benthic {

// What every cell's noise of one evaluation is derived from.
struct NoiseOrigin {
  NoiseKeying keying = NoiseKeying::birth_position;
  std::uint64_t world_seed = 0;
  std::uint64_t genome_hash = 0;
  std::int64_t noise_seed = 0;
  NoiseSeedScope noise_seed_scope = NoiseSeedScope::every_cell;
};

// trunc(x y + z) as the 2016 code computed it (a double truncated toward zero to a 32-bit int;
// out of range or NaN gives INT32_MIN, as x86-64's conversion does), plus the noise seed, modulo
// 2^32: the value std::mt19937's constructor receives.
std::uint32_t birth_position_seed(const Vec3& birth_centre, std::int64_t noise_seed);

class CellNoise {
 public:
  static CellNoise seed_cell(const NoiseOrigin& origin, CellId id);
  static CellNoise daughter(const NoiseOrigin& origin, CellId id, const Vec3& birth_centre);

  // One growing step's draw of N(mean, sd) (the caller keeps its positive part).
  double growth(double mean, double sd);
  // A random unit vector: the axis of a division that has none (`random_axis`), or the partner
  // of a perpendicular division (`random_partner`). Under birth_position they differ in the
  // order of their three draws, as in the 2016 build (see cell_noise.cpp).
  Vec3 random_axis() { return random_unit(DrawOrder::x_first); }
  Vec3 random_partner() { return random_unit(DrawOrder::z_first); }

  friend bool operator==(const CellNoise&, const CellNoise&) = default;

 private:
  enum class DrawOrder { x_first, z_first };
  Vec3 random_unit(DrawOrder order);

  NoiseKeying keying_ = NoiseKeying::birth_position;
  // Spelled out so that the object has no padding: its bytes are its bits (the whole-state
  // golden test hashes them).
  std::uint32_t unused_ = 0;
  RandomStream stream_;                // genome keying
  std::mt19937 generator_;             // birth_position keying
  PolarNormal<double> growth_normal_;  // birth_position: kept across divisions, cache included
};

static_assert(sizeof(CellNoise) ==
                  8 + sizeof(RandomStream) + sizeof(std::mt19937) + sizeof(PolarNormal<double>),
              "CellNoise must have no padding");

// Defined here, inline: a growing cell draws it at every step.
inline double CellNoise::growth(double mean, double sd) {
  if (keying_ == NoiseKeying::genome) return stream_.normal(mean, sd);
  return growth_normal_(generator_, mean, sd);
}

}  // namespace benthic
