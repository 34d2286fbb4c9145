#include "engine/core/world_params.hpp"

#include <cmath>

namespace benthic {

WorldParams world_params(Preset preset) {
  WorldParams p;  // member defaults are the `paper` preset
  if (preset == Preset::original_2016) {
    // SPEC.md, the `original-2016` column of every table.
    p.simulation.seed_position = Vec3{0, -60, 0};
    p.nutrient.sources = 180;
    p.nutrient.quantity = 0.033;
    p.nutrient.depth_coefficient = 0.037;
    p.nutrient.depth_offset = 100.0;
    p.nutrient.reach_exponent = 2;
    p.environment.threshold_sees = ThresholdSees::external;
    p.environment.delay_external_forces = true;
    p.mechanics.radius_damping_mode = RadiusDamping::spring_to_base;
    p.mechanics.collision_factor = 0.5;
    p.energy.growing_rate = 0.015;
    p.growth.daughter_membrane = DaughterMembrane::mother_copy;
    p.morphogen.sources = MorphogenSources::binned;
    p.grn.bias_input = true;
    p.grn.affinity = AffinityRule::original_2016;
    p.descriptors.snapshot_times = {10.0, 20.0, 40.0, 60.0, 100.0};
    p.descriptors.image = ImageRule::original_2016;
    p.descriptors.image_size = 15;
    p.descriptors.image_width = 45.0 * (500.0 / 45.0 + 1.0);  // 45 sub-pixels of pitch 500/45 + 1
  }
  return p;
}

std::vector<std::string> WorldParams::validate() const {
  std::vector<std::string> errors;
  for (std::size_t i = 1; i < descriptors.snapshot_times.size(); ++i)
    if (descriptors.snapshot_times[i] <= descriptors.snapshot_times[i - 1])
      errors.push_back("descriptors.snapshot_times must be strictly increasing");
  if (simulation.seed_position.y() >= 0)
    errors.push_back(
        "world.seed_position must be in the ground (y < 0): the seed starts in the mud");
  if (energy.growing_rate < energy.quiescent_rate)
    errors.push_back("energy.growing_rate must be at least energy.quiescent_rate");
  if (growth.dn_axis_sign != -1.0 && growth.dn_axis_sign != 1.0)
    errors.push_back("growth.dn_axis_sign must be -1 or 1");
  if (duration_steps_overflow()) errors.push_back("world.duration / world.dt exceeds 2^31 steps");
  return errors;
}

bool WorldParams::duration_steps_overflow() const {
  return simulation.duration / simulation.dt > 2.1e9;
}

int WorldParams::max_steps() const {
  return static_cast<int>(std::ceil(simulation.duration / simulation.dt)) + 2;
}

}  // namespace benthic
