#include "engine/world/cell_noise.hpp"

#include <cmath>

namespace benthic {

std::uint32_t birth_position_seed(const Vec3& birth_centre, std::int64_t noise_seed) {
  // The 2016 code also added 10 times the cell's nutrient level, which is still 0 when its
  // constructor reads it: + 0.0 changes no value that survives the truncation.
  const double term = birth_centre.x() * birth_centre.y() + birth_centre.z();
  const bool in_range = term > -2147483649.0 && term < 2147483648.0;
  const std::int32_t truncated = in_range ? static_cast<std::int32_t>(term) : INT32_MIN;
  return static_cast<std::uint32_t>(truncated) + static_cast<std::uint32_t>(noise_seed);
}

CellNoise CellNoise::seed_cell(const NoiseOrigin& origin, CellId id) {
  CellNoise noise;
  noise.keying_ = origin.keying;
  if (origin.keying == NoiseKeying::birth_position) {
    // The 2016 formula at the seed's place gives 0 (SPEC 8): the seed's draw is the noise seed.
    noise.generator_.seed(static_cast<std::uint32_t>(origin.noise_seed));
  } else {
    noise.stream_ = RandomStream(origin.world_seed, Purpose::cell, origin.genome_hash, index_of(id),
                                 static_cast<std::uint64_t>(origin.noise_seed));
  }
  return noise;
}

CellNoise CellNoise::daughter(const NoiseOrigin& origin, CellId id, const Vec3& birth_centre) {
  if (origin.keying == NoiseKeying::genome) return seed_cell(origin, id);
  CellNoise noise;
  noise.keying_ = origin.keying;
  const std::int64_t offset =
      origin.noise_seed_scope == NoiseSeedScope::every_cell ? origin.noise_seed : 0;
  noise.generator_.seed(birth_position_seed(birth_centre, offset));
  return noise;
}

Vec3 CellNoise::random_unit(DrawOrder order) {
  for (;;) {
    Vec3 v;
    if (keying_ == NoiseKeying::genome) {
      // Three arguments of one call, which GCC evaluates last first; kept as it was written,
      // so that results stored under this rule replay.
      v = Vec3(stream_.normal(), stream_.normal(), stream_.normal());
    } else {
      // The 2016 code: three draws of a fresh std::normal_distribution<float_t>(0, 1), float_t
      // being the C library's float, converted to double. At division it filled a braced list
      // (drawn x, y, z in order); for a perpendicular it passed them to a constructor, whose
      // arguments GCC evaluates last first (z, y, x).
      PolarNormal<float> normal;
      const double first = normal(generator_, 0.0f, 1.0f);
      const double second = normal(generator_, 0.0f, 1.0f);
      const double third = normal(generator_, 0.0f, 1.0f);
      v = order == DrawOrder::x_first ? Vec3(first, second, third) : Vec3(third, second, first);
    }
    const double norm = v.norm();
    // A zero vector (which the 2016 code would have turned into NaN) is drawn again.
    if (norm > 1e-12) return v / norm;
  }
}

}  // namespace benthic
