#include "engine/world/world_model.hpp"

namespace benthic {

WorldModel::WorldModel(const WorldParams& world_params, const Genome& genome)
    : params(world_params),
      network(genome, world_params.grn),
      genome_hash(benthic::genome_hash(genome)) {}

}  // namespace benthic
