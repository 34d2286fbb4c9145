#include "engine/world/energy.hpp"

#include <algorithm>

namespace benthic {

double darcy_transfer(const EnergyParams& params, double dt, double area, double dp,
                      double length) {
  return -dt * params.permeability * area * dp /
         std::max(1.0, params.viscosity * std::max(1.0, length));
}

void absorb_energy(const WorldParams& params, const CellStore& cells, CellBiology& bio,
                   std::vector<NutrientSource>& sources) {
  const double dt = params.world.dt;
  const auto& e = params.energy;
  const bool reach_exponent_one = params.nutrient.reach_exponent == 1;
  const double reach2 = params.nutrient.reach * params.nutrient.reach;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const double area = cells.free_area[i];
    // dp = level - sensed < 0 when the sensed value exceeds the level: the cell gains Q > 0.
    if (bio.sensed_light[i] > bio.light[i]) {
      const double dp = std::max(0.0, bio.light[i]) - std::max(0.0, bio.sensed_light[i]);
      bio.light[i] += darcy_transfer(e, dt, area, dp, e.absorption_length);
    }
    const Vec3& at = cells.position[i];
    if (at.y() > params.nutrient.sense_below) continue;  // nothing to absorb
    for (NutrientSource& s : sources) {
      if (s.content <= 0) continue;
      // Out of reach: (d / R)^e r >= 1 means the source offers 0. Tested on squares, with a margin
      // so that the borderline cases still go through the exact formula (the result is the same
      // bits as without this shortcut, which skips ~98% of the sources for a typical cell).
      const double rk = s.content / s.initial;
      const double d2 = (s.position - at).squaredNorm();
      const double scaled = reach_exponent_one ? d2 * rk * rk : d2 * rk;
      if (scaled >= reach2 * (1.0 + 1e-9)) continue;
      const double offered = available_nutrient(params.nutrient, s, at, 1.0);
      if (offered <= bio.nutrient[i]) continue;
      const double dp = std::max(0.0, bio.nutrient[i]) - std::max(0.0, offered);
      const double gained = darcy_transfer(e, dt, area, dp, e.absorption_length);
      s.content -= gained;
      bio.nutrient[i] += gained;
    }
  }
}

namespace {

void exchange(const WorldParams& params, const std::vector<Contact>& contacts,
              std::vector<double>& level) {
  const double dt = params.world.dt;
  for (const Contact& c : contacts) {
    if (c.alpha <= params.adhesion.real_threshold) continue;
    const double dp = std::max(0.0, level[c.b]) - std::max(0.0, level[c.a]);
    const double flow = darcy_transfer(params.energy, dt, c.adhesion_area, dp, c.distance);
    level[c.a] -= flow;
    level[c.b] += flow;
  }
}

}  // namespace

void exchange_energy(const WorldParams& params, const std::vector<Contact>& contacts,
                     CellBiology& bio) {
  exchange(params, contacts, bio.nutrient);
  exchange(params, contacts, bio.light);
}

}  // namespace benthic
