#include "engine/world/behaviour.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/all_finite.hpp"
#include "engine/core/compact.hpp"
#include "engine/mechanics/numerical_error.hpp"
#include "engine/world/grn_coupling.hpp"

namespace benthic {
namespace {

bool starved(const CellBiology& bio, std::size_t i) {
  return bio.light[i] < 0 || bio.nutrient[i] < 0;
}

void check_concentrations(const WorldModel& model, const WorldState& state, std::size_t i) {
  const double* c = state.concentrations(i);
  const int proteins = model.network.protein_count();
  if (all_finite({c, static_cast<std::size_t>(proteins)})) return;
  for (int p = 0; p < proteins; ++p)
    if (!std::isfinite(c[p]))
      throw NumericalError("GRN concentration " + std::to_string(p) + " of cell " +
                           std::to_string(index_of(state.cells.id[i])) + " is not finite");
}

// SPEC 5.3, 5.4: the morphogens cell i emits, and whether it is solid.
void express_outputs(const WorldModel& model, WorldState& state, std::size_t i) {
  const double* c = state.concentrations(i);
  state.biology.emission[i] = emission_from_outputs(model.network, c);
  state.cells.solid[i] =
      output(model.network, c, Output::s) >= output(model.network, c, Output::sT);
}

// Both energies pay `rate` for one step.
void pay(CellBiology& bio, std::size_t i, double rate, double dt) {
  bio.light[i] -= rate * dt;
  bio.nutrient[i] -= rate * dt;
}

// SPEC 5.2 for a quiescent cell: the strongest division output starts a growth when it beats
// both quiescence and apoptosis; otherwise apoptosis beating quiescence kills the cell (its
// energy is lost). A cell that lives pays the quiescent rate. Returns whether it lives.
bool choose_growth(const WorldModel& model, WorldState& state, std::size_t i) {
  const GrnNetwork& network = model.network;
  CellBiology& bio = state.biology;
  const double* c = state.concentrations(i);
  const Output dividers[4] = {Output::d0, Output::d1, Output::d2, Output::dn};
  int best = 0;
  for (int k = 1; k < 4; ++k)
    if (output(network, c, dividers[k]) > output(network, c, dividers[best])) best = k;
  const double d = output(network, c, dividers[best]);
  const double quiescence = output(network, c, Output::q);
  const double apoptosis = output(network, c, Output::a);
  if (d > quiescence && d > apoptosis) {
    bio.state[i] = CellState::growing;
    bio.choice[i] = static_cast<GrowthChoice>(best);
    bio.axis_pending[i] = 1;
  } else if (apoptosis > quiescence) {
    return false;
  }
  pay(bio, i, model.params.energy.quiescent_rate, model.params.simulation.dt);
  return true;
}

// A growing cell below the division volume grows by its noisy rate and pays the growing rate.
void grow(const WorldModel& model, WorldState& state, std::size_t i) {
  const GrowthParams& g = model.params.growth;
  const double dt = model.params.simulation.dt;
  const double gain =
      std::max(0.0, state.biology.noise[i].growth(g.rate_mean * dt, g.rate_sd * dt));
  state.cells.set_relative_volume(i, state.cells.relative_volume[i] + gain, model.params);
  pay(state.biology, i, model.params.energy.growing_rate, dt);
}

// SPEC 5.2: the mother is reset to volume 1 and quiescent, keeps half her energies, and her
// daughter is placed along the division axis, as far as the mother's contact planes allow.
void divide(const WorldModel& model, WorldState& state, std::size_t mother,
            const Physics::CellContacts& known) {
  const WorldParams& params = model.params;
  CellStore& cells = state.cells;
  CellBiology& bio = state.biology;
  const std::vector<Contact>& contacts = state.contacts;
  Vec3 axis = bio.division_axis[mother];
  if (axis.isZero()) axis = bio.noise[mother].random_axis();
  // The mother is reset first, then the daughter placed along the axis, overlapping her.
  cells.set_relative_volume(mother, 1.0, params);
  cells.radius[mother] = cells.rest_radius[mother];
  cells.previous_radius[mother] = cells.rest_radius[mother];
  double reach = params.growth.max_offset;
  // The mother's contacts in contact order: those in the adjacency, then the newer ones.
  const auto cut_reach = [&](const Contact& ct) {
    const bool is_a = ct.a == mother;
    const double cosine = (is_a ? ct.normal : Vec3(-ct.normal)).dot(axis);
    if (cosine > 0) reach = std::min(reach, (is_a ? ct.plane_a : ct.plane_b) / cosine);
  };
  for (std::uint32_t p = known.adjacency.begin(mother); p < known.adjacency.end(mother); ++p)
    cut_reach(contacts[known.adjacency.contact[p]]);
  for (std::size_t k = known.covered; k < contacts.size(); ++k)
    if (contacts[k].a == mother || contacts[k].b == mother) cut_reach(contacts[k]);
  const double s = params.growth.offset_factor * reach;
  cells.position[mother] -= params.growth.mother_shift * s * axis;
  const Vec3 daughter_at = cells.position[mother] + s * axis;

  bio.light[mother] *= 0.5;
  bio.nutrient[mother] *= 0.5;
  bio.state[mother] = CellState::quiescent;
  bio.choice[mother] = GrowthChoice::none;
  bio.division_axis[mother].setZero();

  const CellId id{state.next_id++};
  const std::size_t d = cells.add(id, daughter_at, 1.0, params);
  if (params.growth.daughter_membrane == DaughterMembrane::mother_copy) {
    // The 2016 daughter's membrane was a copy of her mother's: until her first physics update
    // her pressure (a GRN input) and her area (free, as she has no contact yet) are the mother's.
    cells.pressure[d] = cells.pressure[mother];
    cells.volume[d] = cells.volume[mother];
    cells.area[d] = cells.area[mother];
    cells.free_area[d] = cells.area[mother];
  }
  bio.add_daughter(mother, cells.id[mother],
                   CellNoise::daughter(model.noise_origin(), id, daughter_at));
  Eigen::MatrixXd& grn = state.grn;
  if (static_cast<Eigen::Index>(d) >= grn.cols())
    grn.conservativeResize(Eigen::NoChange, 2 * grn.cols());
  grn.col(static_cast<Eigen::Index>(d)) = grn.col(static_cast<Eigen::Index>(mother));
}

// SPEC 5.2 for a living cell: a quiescent one chooses, a growing one divides or grows. Returns
// whether the cell lives.
bool live_life_cycle(const WorldModel& model, WorldState& state, std::size_t i,
                     const Physics::CellContacts& known) {
  if (state.biology.state[i] == CellState::quiescent) return choose_growth(model, state, i);
  if (state.cells.relative_volume[i] >= model.params.growth.division_volume)
    divide(model, state, i, known);
  else
    grow(model, state, i);
  return true;
}

// The cells whose keep flag is 0 leave every array; the others keep their order.
void remove_dead(WorldState& state, WorldScratch& scratch, const std::vector<std::uint8_t>& keep) {
  // Columns before the first dead cell stay where they are.
  Eigen::MatrixXd& grn = state.grn;
  const std::size_t first = first_removed(keep, keep.size());
  Eigen::Index out = static_cast<Eigen::Index>(first);
  for (std::size_t i = first; i < keep.size(); ++i)
    if (keep[i]) {
      if (out != static_cast<Eigen::Index>(i)) grn.col(out) = grn.col(static_cast<Eigen::Index>(i));
      ++out;
    }
  remap_contacts(state.contacts, keep);
  scratch.physics.remove_cells(keep);
  state.cells.compact(keep);
  state.biology.compact(keep);
}

}  // namespace

void behave(const WorldModel& model, WorldState& state, WorldScratch& scratch) {
  const std::size_t n = state.cells.size();
  model.network.step_cells(state.grn.leftCols(static_cast<Eigen::Index>(n)));
  // Division reads the mother's contacts; those before the daughters born in this phase.
  const Physics::CellContacts known = scratch.physics.contacts_of_cells(state.contacts, n);
  // Every cell's concentrations at once (contiguous columns): when all are finite, no cell's
  // check below can fail (the loop changes no column of its cells), so none is made.
  const bool all_concentrations_finite =
      all_finite({state.grn.data(), n * static_cast<std::size_t>(state.grn.rows())});
  std::vector<std::uint8_t>& keep = scratch.keep;
  keep.assign(n, 1);
  bool any_dead = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (starved(state.biology, i)) {
      keep[i] = 0, any_dead = true;
      continue;
    }
    state.biology.age[i] += model.params.simulation.dt;
    if (!all_concentrations_finite) check_concentrations(model, state, i);
    express_outputs(model, state, i);
    if (!live_life_cycle(model, state, i, known)) keep[i] = 0, any_dead = true;
  }
  if (any_dead) {
    keep.resize(state.cells.size(), 1);  // daughters born this step are alive
    remove_dead(state, scratch, keep);
  }
}

}  // namespace benthic
