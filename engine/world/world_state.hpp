// Everything a step changes (MuJoCo's mjData): the clock, the cells' mechanics and biology, their
// contacts, the nutrient sources and the GRN concentrations. Plain data: with the model it
// determines every later step, so copying it copies the world.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/world/cell_biology.hpp"
#include "engine/world/nutrient_source.hpp"
#include "engine/world/recorder.hpp"
#include "engine/world/world_model.hpp"

namespace benthic {

struct WorldState {
  double clock = 0;
  int steps = 0;
  std::uint32_t next_id = 0;  // the id of the next cell born
  CellStore cells;
  CellBiology biology;  // parallel to cells
  std::vector<Contact> contacts;
  std::vector<NutrientSource> sources;
  Eigen::MatrixXd grn;  // N x capacity; the first cell_count() columns are the cells'

  std::size_t cell_count() const { return cells.size(); }
  // The GRN concentrations of cell i (one column of N values).
  const double* concentrations(std::size_t i) const {
    return grn.col(static_cast<Eigen::Index>(i)).data();
  }

  // Calls f on every array of the state, in this order: the arrays of `cells`, those of
  // `biology`, `contacts`, the cells' GRN concentrations (one span, cell after cell) and
  // `sources`. The scalars (clock, steps, next_id) are read as members.
  template <class F>
  void for_each_array(F&& f) {
    cells.for_each_array(f);
    biology.for_each_array(f);
    f(contacts);
    f(std::span<double>(grn.data(), cell_count() * static_cast<std::size_t>(grn.rows())));
    f(sources);
  }
};

// The state at time 0: the seed cell at world.seed_position with the seed's energies and GRN
// concentrations, and the nutrient sources of world.seed.
WorldState initial_state(const WorldModel& model);

// The view of the organism a recorder receives; valid while the state does not change.
Frame frame_of(const WorldState& state);

}  // namespace benthic
