#include "engine/world/world_step.hpp"

#include <cmath>

#include "engine/world/behaviour.hpp"
#include "engine/world/energy.hpp"
#include "engine/world/grn_coupling.hpp"

namespace benthic {
namespace {

// The nutrient field from the sources as they are now.
void update_nutrient_field(const WorldState& state, WorldScratch& scratch) {
  scratch.nutrient_field.update(state.sources, scratch.unseen_drains);
  scratch.unseen_drains.clear();
}

// The axis along which cell i will divide (SPEC 5.2): the nutrient gradient for dn; else its
// morphogen's gradient, or for a perpendicular division its cross product with morphogen 0's
// gradient (or with a random partner). Zero: a random axis at division.
Vec3 division_axis(const WorldModel& model, WorldState& state, WorldScratch& scratch,
                   std::size_t i) {
  CellBiology& bio = state.biology;
  const GrnNetwork& network = model.network;
  const GrowthParams& growth = model.params.growth;
  const Vec3& at = state.cells.position[i];
  if (bio.choice[i] == GrowthChoice::dn)
    return growth.dn_axis_sign * scratch.nutrient_field.gradient(at);
  const int m = static_cast<int>(bio.choice[i]);
  const MorphogenGradients g = scratch.morphogens.gradients(at);
  const double* c = state.concentrations(i);
  const Output divide_along[kMorphogens] = {Output::d0, Output::d1, Output::d2};
  const bool perpendicular = output(network, c, Output::pd) > output(network, c, divide_along[m]);
  if (g[m].isZero() || !perpendicular) return g[m];  // uphill; zero becomes random at division
  const bool parallel =
      !g[0].isZero() && std::abs(g[m].dot(g[0])) >= 1.0 - growth.parallel_tolerance;
  const Vec3 other = (m == 0 || g[0].isZero() || parallel) ? bio.noise[i].random_partner() : g[0];
  const Vec3 axis = g[m].cross(other);
  return axis.norm() > 0 ? Vec3(axis.normalized()) : axis;
}

// Whether stage 5 reads the morphogen field: a cell's refresh is due, or a division axis follows
// a morphogen's gradient (dn follows the nutrient's).
bool morphogens_read(const CellBiology& bio, std::size_t cells) {
  for (std::size_t i = 0; i < cells; ++i)
    if (bio.morphogen_timer[i] == 0 || (bio.axis_pending[i] && bio.choice[i] != GrowthChoice::dn))
      return true;
  return false;
}

}  // namespace

void step(const WorldModel& model, WorldState& state, WorldScratch& scratch) {
  // 1. The clock advances at the start of the step.
  state.clock += model.params.simulation.dt;
  ++state.steps;
  sense(model, state, scratch);
  transfer_energy(model, state, scratch);
  // The emitters are built afresh from the cells each time: on a step that does not read them,
  // they need not be built.
  if (morphogens_read(state.biology, state.cell_count())) place_morphogen_emitters(state, scratch);
  write_grn_inputs(model, state, scratch);
  // 6. Physics: contacts, forces, radii, integration, new contacts.
  scratch.physics.step(model.params, state.cells, state.contacts);
  behave(model, state, scratch);
}

void sense(const WorldModel& model, WorldState& state, WorldScratch& scratch) {
  update_nutrient_field(state, scratch);
  scratch.nutrient_field.sense(state.cells.position, state.biology.sensed_nutrient);
  sense_light(model.params.light, state.cells.position, state.cells.radius,
              state.biology.sensed_light, scratch.light);
}

void transfer_energy(const WorldModel& model, WorldState& state, WorldScratch& scratch) {
  // Only absorption changes the sources (its scratch follows every drain); the nutrient field
  // hears of the sources it drained. Sensing indexed the same sources just before: absorption's
  // index copies its buckets.
  absorb_energy(model.params, state.cells, state.biology, state.sources, scratch.absorption,
                SourceChanges::only_absorption, &scratch.nutrient_field.source_index());
  const std::span<const std::uint32_t> drained = scratch.absorption.drained();
  scratch.unseen_drains.insert(scratch.unseen_drains.end(), drained.begin(), drained.end());
  exchange_energy(model.params, state.contacts, state.biology);
}

void place_morphogen_emitters(const WorldState& state, WorldScratch& scratch) {
  scratch.morphogens.rebuild(state.cells.position, state.biology.emission);
}

void write_grn_inputs(const WorldModel& model, WorldState& state, WorldScratch& scratch) {
  CellBiology& bio = state.biology;
  const std::size_t n = state.cells.size();
  scratch.due.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (bio.morphogen_timer[i] == 0) scratch.due.push_back(i);
  scratch.morphogens.refresh(state.cells.position, scratch.due, bio.sensed_morphogen);
  bool gradient_needed = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (bio.morphogen_timer[i] == 0)
      bio.morphogen_timer[i] = model.params.morphogen.refresh_interval;
    --bio.morphogen_timer[i];
    gradient_needed |= bio.axis_pending[i] && bio.choice[i] == GrowthChoice::dn;
    GrnInputs in;
    in.morphogen = bio.sensed_morphogen[i];
    in.nutrient = bio.nutrient[i];
    in.light = bio.light[i];
    in.sensed_nutrient = bio.sensed_nutrient[i];
    in.sensed_light = bio.sensed_light[i];
    in.age = bio.age[i];
    in.pressure = state.cells.pressure[i];
    write_inputs(model.network, in, state.grn.col(static_cast<Eigen::Index>(i)).data());
  }
  // The nutrient gradient reads the sources as absorption left them.
  if (gradient_needed) update_nutrient_field(state, scratch);
  for (std::size_t i = 0; i < n; ++i) {
    if (!bio.axis_pending[i]) continue;
    bio.division_axis[i] = division_axis(model, state, scratch, i);
    bio.axis_pending[i] = 0;
  }
}

}  // namespace benthic
