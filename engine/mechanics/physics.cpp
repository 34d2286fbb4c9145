#include "engine/mechanics/physics.hpp"

#include <cmath>
#include <string>

#include "engine/mechanics/contact_forces.hpp"
#include "engine/mechanics/environment_forces.hpp"
#include "engine/mechanics/integrator.hpp"
#include "engine/mechanics/numerical_error.hpp"
#include "engine/mechanics/volume.hpp"

namespace benthic {

void Physics::step(const WorldParams& params, CellStore& cells, std::vector<Contact>& contacts) {
  const bool delayed = params.environment.delay_external_forces;
  const bool threshold_on_total = params.environment.threshold_sees == ThresholdSees::total;

  // 6a: A from the planes of the previous contact update (V follows in 6c); forces reset.
  compute_areas(cells, contacts, params);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    cells.force[i] = cells.applied_force[i];
    if (delayed) cells.force[i] += cells.queued_force[i];
    cells.torque[i].setZero();
  }
  // 6b: the water's forces; the 2016 ground rule sees only these external forces.
  apply_water_forces(cells, params);
  if (!threshold_on_total) apply_ground_threshold(cells, params);
  // 6c: every contact; 6d: V with the new planes (A is not recomputed) and the free areas, in
  // the same pass over the contacts (the free areas read only A and the new disks, which the
  // pressures and radii below do not change).
  apply_contact_forces_and_measure(cells, contacts, params);
  // 6d: pressure, radius, integration.
  update_pressures_and_radii(cells, params);
  apply_angular_damping(cells, params);
  if (threshold_on_total) apply_ground_threshold(cells, params);
  integrate(cells, params);
  check_finite(cells);
  // 6e: new contacts.
  search_.find_new_contacts(cells, contacts, params);
}

namespace {

// 0 when every value of cell i's state is finite, else NaN: v - v is 0 for a finite v and NaN
// for an infinity or a NaN, and a NaN survives the sum.
double non_finite_probe(const CellStore& cells, std::size_t i) {
  const auto probe = [](const Vec3& v) {
    return (v.x() - v.x()) + (v.y() - v.y()) + (v.z() - v.z());
  };
  return probe(cells.position[i]) + probe(cells.velocity[i]) + probe(cells.angular_velocity[i]) +
         (cells.radius[i] - cells.radius[i]) + (cells.pressure[i] - cells.pressure[i]);
}

}  // namespace

void check_finite(const CellStore& cells) {
  // One sum over every cell, without a branch per value: the search for the first culprit
  // below, for the message, runs only when it is not 0.
  double probe = 0.0;
  for (std::size_t i = 0; i < cells.size(); ++i) probe += non_finite_probe(cells, i);
  if (probe == 0.0) return;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (!cells.position[i].allFinite() || !cells.velocity[i].allFinite() ||
        !cells.angular_velocity[i].allFinite() || !std::isfinite(cells.radius[i]) ||
        !std::isfinite(cells.pressure[i]))
      throw NumericalError("non-finite state of cell " + std::to_string(index_of(cells.id[i])) +
                           " (index " + std::to_string(i) + ")");
  }
}

}  // namespace benthic
