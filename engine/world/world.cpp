#include "engine/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/compact.hpp"
#include "engine/mechanics/numerical_error.hpp"
#include "engine/world/energy.hpp"
#include "engine/world/grn_coupling.hpp"

namespace benthic {

World::World(const WorldParams& params, const Genome& genome)
    : params_(params),
      network_(genome, params.grn),
      genome_hash_(genome_hash(genome)),
      sources_(generate_nutrient_sources(params)),
      nutrient_field_(params.nutrient),
      morphogens_(params.morphogen) {
  const CellId seed{next_id_++};
  cells_.add(seed, params_.world.seed_position, 1.0, params_);
  bio_.add(kNoCell, params_.world.seed_light, params_.world.seed_nutrient,
           CellNoise::seed_cell(noise_origin(), seed));
  grn_ = network_.initial_concentrations(16);
}

void World::step() {
  // 1. The clock advances at the start of the step.
  clock_ += params_.world.dt;
  ++steps_;
  // 2. Sensing, 3. energy, 4. morphogen emitters from the last behaviour phase's emissions.
  sense();
  // Only absorption changes the sources (its scratch follows every drain); the nutrient field
  // hears of the sources it drained.
  absorb_energy(params_, cells_, bio_, sources_, absorption_scratch_,
                SourceChanges::only_absorption);
  unseen_drains_.insert(unseen_drains_.end(), absorption_scratch_.drained.begin(),
                        absorption_scratch_.drained.end());
  exchange_energy(params_, contacts_, bio_);
  morphogens_.rebuild(cells_.position, bio_.emission);
  // 5. GRN inputs (and the division axes of cells whose growth started last step).
  write_grn_inputs();
  // 6. Physics: contacts, forces, radii, integration, new contacts.
  physics_.step(params_, cells_, contacts_);
  // 7. Behaviour, 8. daughters are already at the end of the list; the dead are removed.
  behave();
}

void World::update_nutrient_field() {
  nutrient_field_.update(sources_, unseen_drains_);
  unseen_drains_.clear();
}

void World::sense() {
  update_nutrient_field();
  nutrient_field_.sense(cells_.position, bio_.sensed_nutrient);
  sense_light(params_.light, cells_.position, cells_.radius, bio_.sensed_light, light_scratch_);
}

void World::write_grn_inputs() {
  const std::size_t n = cells_.size();
  due_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (bio_.morphogen_timer[i] == 0) due_.push_back(i);
  morphogens_.refresh(cells_.position, due_, bio_.sensed_morphogen);
  bool gradient_needed = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (bio_.morphogen_timer[i] == 0) bio_.morphogen_timer[i] = params_.morphogen.refresh_interval;
    --bio_.morphogen_timer[i];
    gradient_needed |= bio_.axis_pending[i] && bio_.choice[i] == GrowthChoice::dn;
    GrnInputs in;
    in.morphogen = bio_.sensed_morphogen[i];
    in.nutrient = bio_.nutrient[i];
    in.light = bio_.light[i];
    in.sensed_nutrient = bio_.sensed_nutrient[i];
    in.sensed_light = bio_.sensed_light[i];
    in.age = bio_.age[i];
    in.pressure = cells_.pressure[i];
    write_inputs(network_, in, grn_.col(i).data());
  }
  // The nutrient gradient reads the sources as absorption left them.
  if (gradient_needed) update_nutrient_field();
  for (std::size_t i = 0; i < n; ++i) {
    if (!bio_.axis_pending[i]) continue;
    bio_.division_axis[i] = division_axis(i);
    bio_.axis_pending[i] = 0;
  }
}

Vec3 World::division_axis(std::size_t i) {
  const Vec3& at = cells_.position[i];
  if (bio_.choice[i] == GrowthChoice::dn)
    return params_.growth.dn_axis_sign * nutrient_field_.gradient(at);
  const int m = static_cast<int>(bio_.choice[i]);
  const MorphogenGradients g = morphogens_.gradients(at);
  const double* c = concentrations(i);
  const Output divide_along[kMorphogens] = {Output::d0, Output::d1, Output::d2};
  const bool perpendicular = output(network_, c, Output::pd) > output(network_, c, divide_along[m]);
  if (g[m].isZero() || !perpendicular) return g[m];  // uphill; zero becomes random at division
  const bool parallel =
      !g[0].isZero() && std::abs(g[m].dot(g[0])) >= 1.0 - params_.growth.parallel_tolerance;
  const Vec3 other = (m == 0 || g[0].isZero() || parallel) ? bio_.noise[i].random_partner() : g[0];
  const Vec3 axis = g[m].cross(other);
  return axis.norm() > 0 ? Vec3(axis.normalized()) : axis;
}

NoiseOrigin World::noise_origin() const {
  return {params_.world.noise_keying, static_cast<std::uint64_t>(params_.world.seed), genome_hash_,
          params_.world.noise_seed, params_.world.noise_seed_scope};
}

void World::behave() {
  const std::size_t n = cells_.size();
  const double dt = params_.world.dt;
  const auto& energy = params_.energy;
  network_.step_cells(grn_.leftCols(static_cast<Eigen::Index>(n)));
  // The contact search's adjacency describes these cells and the contacts before its new ones
  // (divide reads those from the array); rebuilt here only if it does not match them.
  const ContactAdjacency* adjacency = &physics_.adjacency();
  std::size_t covered = physics_.adjacency_contacts();
  if (adjacency->offset.size() != n + 1 || covered > contacts_.size() ||
      adjacency->contact.size() != 2 * covered) {
    adjacency_.rebuild(contacts_, n);
    adjacency = &adjacency_;
    covered = contacts_.size();
  }
  keep_.assign(n, 1);
  bool any_dead = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (bio_.light[i] < 0 || bio_.nutrient[i] < 0) {
      keep_[i] = 0, any_dead = true;
      continue;
    }
    bio_.age[i] += dt;
    const double* c = concentrations(i);
    for (int p = 0; p < network_.protein_count(); ++p)
      if (!std::isfinite(c[p]))
        throw NumericalError("GRN concentration " + std::to_string(p) + " of cell " +
                             std::to_string(index_of(cells_.id[i])) + " is not finite");
    bio_.emission[i] = emission_from_outputs(network_, c);
    cells_.solid[i] = output(network_, c, Output::s) >= output(network_, c, Output::sT);

    if (bio_.state[i] == CellState::quiescent) {
      const Output dividers[4] = {Output::d0, Output::d1, Output::d2, Output::dn};
      int best = 0;
      for (int k = 1; k < 4; ++k)
        if (output(network_, c, dividers[k]) > output(network_, c, dividers[best])) best = k;
      const double d = output(network_, c, dividers[best]);
      const double quiescence = output(network_, c, Output::q);
      const double apoptosis = output(network_, c, Output::a);
      if (d > quiescence && d > apoptosis) {
        bio_.state[i] = CellState::growing;
        bio_.choice[i] = static_cast<GrowthChoice>(best);
        bio_.axis_pending[i] = 1;
      } else if (apoptosis > quiescence) {
        keep_[i] = 0, any_dead = true;  // apoptosis: its energy is lost
        continue;
      }
      bio_.light[i] -= energy.quiescent_rate * dt;
      bio_.nutrient[i] -= energy.quiescent_rate * dt;
    } else if (cells_.relative_volume[i] >= params_.growth.division_volume) {
      divide(i, *adjacency, covered);
    } else {
      const auto& g = params_.growth;
      const double gain = std::max(0.0, bio_.noise[i].growth(g.rate_mean * dt, g.rate_sd * dt));
      cells_.set_relative_volume(i, cells_.relative_volume[i] + gain, params_);
      bio_.light[i] -= energy.growing_rate * dt;
      bio_.nutrient[i] -= energy.growing_rate * dt;
    }
  }
  if (any_dead) {
    keep_.resize(cells_.size(), 1);  // daughters born this step are alive
    remove_dead(keep_);
  }
}

void World::divide(std::size_t mother, const ContactAdjacency& adjacency, std::size_t covered) {
  Vec3 axis = bio_.division_axis[mother];
  if (axis.isZero()) axis = bio_.noise[mother].random_axis();
  // The mother is reset first, then the daughter placed along the axis, overlapping her.
  cells_.set_relative_volume(mother, 1.0, params_);
  cells_.radius[mother] = cells_.rest_radius[mother];
  cells_.previous_radius[mother] = cells_.rest_radius[mother];
  double reach = params_.growth.max_offset;
  // The mother's contacts in contact order: those in the adjacency, then the newer ones.
  const auto cut_reach = [&](const Contact& ct) {
    const bool is_a = ct.a == mother;
    const double cosine = (is_a ? ct.normal : Vec3(-ct.normal)).dot(axis);
    if (cosine > 0) reach = std::min(reach, (is_a ? ct.plane_a : ct.plane_b) / cosine);
  };
  for (std::uint32_t p = adjacency.begin(mother); p < adjacency.end(mother); ++p)
    cut_reach(contacts_[adjacency.contact[p]]);
  for (std::size_t k = covered; k < contacts_.size(); ++k)
    if (contacts_[k].a == mother || contacts_[k].b == mother) cut_reach(contacts_[k]);
  const double s = params_.growth.offset_factor * reach;
  cells_.position[mother] -= params_.growth.mother_shift * s * axis;
  const Vec3 daughter_at = cells_.position[mother] + s * axis;

  bio_.light[mother] *= 0.5;
  bio_.nutrient[mother] *= 0.5;
  bio_.state[mother] = CellState::quiescent;
  bio_.choice[mother] = GrowthChoice::none;
  bio_.division_axis[mother].setZero();

  const CellId id{next_id_++};
  const std::size_t d = cells_.add(id, daughter_at, 1.0, params_);
  if (params_.growth.daughter_membrane == DaughterMembrane::mother_copy) {
    // The 2016 daughter's membrane was a copy of her mother's: until her first physics update
    // her pressure (a GRN input) and her area (free, as she has no contact yet) are the mother's.
    cells_.pressure[d] = cells_.pressure[mother];
    cells_.volume[d] = cells_.volume[mother];
    cells_.area[d] = cells_.area[mother];
    cells_.free_area[d] = cells_.area[mother];
  }
  bio_.add_daughter(mother, cells_.id[mother],
                    CellNoise::daughter(noise_origin(), id, daughter_at));
  if (static_cast<Eigen::Index>(d) >= grn_.cols())
    grn_.conservativeResize(Eigen::NoChange, 2 * grn_.cols());
  grn_.col(static_cast<Eigen::Index>(d)) = grn_.col(static_cast<Eigen::Index>(mother));
}

void World::remove_dead(const std::vector<std::uint8_t>& keep) {
  // Columns before the first dead cell stay where they are.
  const std::size_t first = first_removed(keep, keep.size());
  Eigen::Index out = static_cast<Eigen::Index>(first);
  for (std::size_t i = first; i < keep.size(); ++i)
    if (keep[i]) {
      if (out != static_cast<Eigen::Index>(i))
        grn_.col(out) = grn_.col(static_cast<Eigen::Index>(i));
      ++out;
    }
  remap_contacts(contacts_, keep);
  physics_.remove_cells(keep);
  cells_.compact(keep);
  bio_.compact(keep);
}

Frame World::frame() const {
  Frame f;
  f.step = steps_;
  f.clock = clock_;
  f.id = cells_.id;
  f.parent = bio_.parent;
  f.position = cells_.position;
  f.radius = cells_.radius;
  f.light = bio_.light;
  f.nutrient = bio_.nutrient;
  f.state = bio_.state;
  return f;
}

}  // namespace benthic
