#include "engine/world/cell_biology.hpp"

#include <utility>

#include "engine/core/compact.hpp"

namespace benthic {

void CellBiology::add(CellId parent_id, double light_level, double nutrient_level,
                      CellNoise cell_noise) {
  parent.push_back(parent_id);
  light.push_back(light_level);
  nutrient.push_back(nutrient_level);
  state.push_back(CellState::quiescent);
  age.push_back(0.0);
  choice.push_back(GrowthChoice::none);
  axis_pending.push_back(0);
  division_axis.push_back(Vec3::Zero());
  morphogen_timer.push_back(0);
  sensed_morphogen.push_back({0.0, 0.0, 0.0});
  emission.push_back({0.0, 0.0, 0.0});
  sensed_nutrient.push_back(0.0);
  sensed_light.push_back(0.0);
  noise.push_back(std::move(cell_noise));
}

void CellBiology::add_daughter(std::size_t mother, CellId mother_id, CellNoise cell_noise) {
  add(mother_id, light[mother], nutrient[mother], std::move(cell_noise));
  const std::size_t d = size() - 1;
  sensed_morphogen[d] = sensed_morphogen[mother];
  emission[d] = emission[mother];
  sensed_nutrient[d] = sensed_nutrient[mother];
  sensed_light[d] = sensed_light[mother];
}

void CellBiology::compact(const std::vector<std::uint8_t>& keep) {
  for_each_array([&](auto& values) { benthic::compact(values, keep); });
}

}  // namespace benthic
