#include "engine/grn/random_genome.hpp"

#include "engine/grn/network.hpp"

namespace benthic {

Protein random_protein(const GrnParams& params, RandomStream& random) {
  Protein p;
  p.id = static_cast<int>(random.between(0, params.precision));
  p.enh = static_cast<int>(random.between(0, params.precision));
  p.inh = static_cast<int>(random.between(0, params.precision));
  return p;
}

Genome random_genome(const GrnParams& params, const RandomGenomeShape& shape,
                     RandomStream& random) {
  auto draw = [&](int count) {
    std::vector<Protein> proteins;
    proteins.reserve(count);
    for (int i = 0; i < count; ++i) proteins.push_back(random_protein(params, random));
    return proteins;
  };
  Genome g;
  g.inputs = draw(grn_input_count(params));
  g.outputs = draw(kOutputs);
  g.regulatory = draw(shape.regulatory);
  g.beta = random.uniform(shape.coefficient_min, shape.coefficient_max);
  g.delta = random.uniform(shape.coefficient_min, shape.coefficient_max);
  return g;
}

}  // namespace benthic
