// The biology of every cell (SPEC.md §4, §5), structure-of-arrays parallel to the mechanical
// CellStore and in the same creation order: energies, life-cycle state, sensed values,
// morphogen emission, and the cell's own noise.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/core/ids.hpp"
#include "engine/core/vec.hpp"
#include "engine/world/cell_noise.hpp"
#include "engine/world/morphogens.hpp"

namespace benthic {

enum class CellState : std::uint8_t { quiescent, growing };

// Which output started a growth, and so chooses the division axis (SPEC 5.2).
enum class GrowthChoice : std::int8_t { none = -1, d0 = 0, d1 = 1, d2 = 2, dn = 3 };

struct CellBiology {
  std::vector<CellId> parent;    // kNoCell for the seed
  std::vector<double> light;     // light level
  std::vector<double> nutrient;  // nutrient level
  std::vector<CellState> state;
  std::vector<double> age;
  std::vector<GrowthChoice> choice;        // the output that won when growth started
  std::vector<std::uint8_t> axis_pending;  // growth started last step: axis computed this step
  std::vector<Vec3> division_axis;         // world coordinates; zero means random at division
  std::vector<int> morphogen_timer;        // steps until the next refresh; 0 = due now
  std::vector<MorphogenLevels> sensed_morphogen;  // c_0, c_1, c_2
  std::vector<MorphogenLevels> emission;          // m_i of the last behaviour phase
  std::vector<double> sensed_nutrient;            // c_n
  std::vector<double> sensed_light;               // c_l
  std::vector<CellNoise> noise;                   // growth noise and random axes (SPEC 8)

  std::size_t size() const { return light.size(); }
  void add(CellId parent_id, double light_level, double nutrient_level, CellNoise cell_noise);
  // Appends a daughter of cell `mother` (SPEC 5.2): copies of the emission, sensed values and
  // energies (already halved by the caller), age 0, quiescent, morphogen timer due.
  void add_daughter(std::size_t mother, CellId mother_id, CellNoise cell_noise);
  void compact(const std::vector<std::uint8_t>& keep);

  // Calls f on every per-cell array, so that whole-store operations list the fields once.
  template <class F>
  void for_each_array(F&& f) {
    f(parent), f(light), f(nutrient), f(state), f(age), f(choice), f(axis_pending);
    f(division_axis), f(morphogen_timer), f(sensed_morphogen), f(emission), f(sensed_nutrient);
    f(sensed_light), f(noise);
  }
};

}  // namespace benthic
