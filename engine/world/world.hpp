// The cell world of one evaluation: an organism growing from its seed in the sea and the mud.
// `step()` is one time step in the order of SPEC.md §5.1. The parameters and the genome's network
// are constant; everything else is the world's state.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"
#include "engine/grn/network.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/contact.hpp"
#include "engine/mechanics/physics.hpp"
#include "engine/world/cell_biology.hpp"
#include "engine/world/energy.hpp"
#include "engine/world/light.hpp"
#include "engine/world/morphogens.hpp"
#include "engine/world/nutrient_sources.hpp"
#include "engine/world/recorder.hpp"

namespace benthic {

class World {
 public:
  // The seed cell at world.seed_position with the seed's energies, and the nutrient sources of
  // world.seed. Throws std::invalid_argument when the genome does not fit the GRN parameters.
  World(const WorldParams& params, const Genome& genome);

  // One time step (SPEC 5.1). Throws NumericalError when the state stops being finite.
  void step();

  double clock() const { return clock_; }
  int steps() const { return steps_; }
  std::size_t cell_count() const { return cells_.size(); }
  const CellStore& cells() const { return cells_; }
  const CellBiology& biology() const { return bio_; }
  const std::vector<Contact>& contacts() const { return contacts_; }
  const std::vector<NutrientSource>& sources() const { return sources_; }
  const GrnNetwork& network() const { return network_; }
  // The GRN concentrations of cell i (one column of N values).
  const double* concentrations(std::size_t i) const { return grn_.col(i).data(); }
  Frame frame() const;

  // For tests of the energy model: the levels of cell i.
  CellBiology& biology_for_test() { return bio_; }

 private:
  void sense();
  // The nutrient field from the sources as they are now.
  void update_nutrient_field();
  void write_grn_inputs();
  Vec3 division_axis(std::size_t i);
  void behave();
  // `adjacency` lists the contacts [0, covered); the mother's later ones are searched for.
  void divide(std::size_t mother, const ContactAdjacency& adjacency, std::size_t covered);
  NoiseOrigin noise_origin() const;
  void remove_dead(const std::vector<std::uint8_t>& keep);

  WorldParams params_;
  GrnNetwork network_;
  std::uint64_t genome_hash_;

  double clock_ = 0;
  int steps_ = 0;
  std::uint32_t next_id_ = 0;
  CellStore cells_;
  CellBiology bio_;
  std::vector<Contact> contacts_;
  std::vector<NutrientSource> sources_;
  Eigen::MatrixXd grn_;  // N x capacity; the first cell_count() columns are the cells'

  // Reusable scratch.
  Physics physics_;
  NutrientField nutrient_field_;
  MorphogenField morphogens_;
  LightScratch light_scratch_;
  ContactAdjacency adjacency_;
  AbsorptionScratch absorption_scratch_;
  std::vector<std::uint32_t> unseen_drains_;  // sources drained since the field's last update
  std::vector<std::size_t> due_;
  std::vector<std::uint8_t> keep_;
};

}  // namespace benthic
