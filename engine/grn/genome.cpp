#include "engine/grn/genome.hpp"

#include <bit>

#include "engine/core/random.hpp"

namespace benthic {

std::uint64_t genome_hash(const Genome& g) {
  std::uint64_t h = 0x6265'6e74'6869'6321ULL;  // "benthic!"
  auto add_list = [&](const std::vector<Protein>& list) {
    h = hash_combine(h, list.size());
    for (const Protein& p : list)
      h = hash_combine(h, (static_cast<std::uint64_t>(p.id) << 32) |
                              (static_cast<std::uint64_t>(p.enh) << 16) |
                              static_cast<std::uint64_t>(p.inh));
  };
  add_list(g.inputs);
  add_list(g.outputs);
  add_list(g.regulatory);
  h = hash_combine(h, std::bit_cast<std::uint64_t>(g.beta));
  h = hash_combine(h, std::bit_cast<std::uint64_t>(g.delta));
  return h;
}

}  // namespace benthic
