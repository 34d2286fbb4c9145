#include "evo/crossover.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

#include "evo/initial_genome.hpp"

namespace benthic {
namespace {

std::vector<AlignedPair> align_greedy_in_random_order(const std::vector<Protein>& r1,
                                                      const std::vector<Protein>& r2,
                                                      const EvolutionParams& params,
                                                      RandomStream& rng) {
  std::vector<std::size_t> order(r1.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = order.size(); i > 1; --i)  // Fisher-Yates
    std::swap(order[i - 1], order[rng.below(i)]);

  std::vector<bool> taken(r2.size(), false);
  std::vector<AlignedPair> pairs;
  for (std::size_t i : order) {
    std::size_t closest = r2.size();
    double closest_distance = params.alignment_threshold;  // a pair needs D < threshold
    for (std::size_t j = 0; j < r2.size(); ++j) {
      if (taken[j]) continue;
      const double d = protein_distance(AlignmentRule::paper, r1[i], r2[j]);
      if (d < closest_distance) closest = j, closest_distance = d;
    }
    if (closest == r2.size()) continue;
    taken[closest] = true;
    pairs.push_back({i, closest});
  }
  return pairs;
}

// Taking the closest free pair again and again is taking the candidate pairs in increasing
// distance order and keeping those whose two proteins are still free. Among equal distances
// the 2016 code took the first pair of its scan, which ran over both parents' proteins in the
// lexicographic order of their names (r0, r1, r10, r11, ..., r2: SPEC 8).
std::vector<AlignedPair> align_globally_closest_first(const std::vector<Protein>& r1,
                                                      const std::vector<Protein>& r2,
                                                      const EvolutionParams& params) {
  struct Candidate {
    double distance;
    std::size_t first_rank, second_rank;  // places in the name order
    std::size_t first, second;
  };
  const std::vector<std::size_t> names1 = regulatory_name_order(r1.size());
  const std::vector<std::size_t> names2 = regulatory_name_order(r2.size());
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < names1.size(); ++a)
    for (std::size_t b = 0; b < names2.size(); ++b) {
      const std::size_t i = names1[a], j = names2[b];
      const double d = protein_distance(AlignmentRule::original_2016, r1[i], r2[j]);
      if (d < params.alignment_threshold) candidates.push_back({d, a, b, i, j});
    }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.distance, x.first_rank, x.second_rank) <
           std::tie(y.distance, y.first_rank, y.second_rank);
  });

  std::vector<bool> taken1(r1.size(), false), taken2(r2.size(), false);
  std::vector<AlignedPair> pairs;
  const auto max_pairs = static_cast<std::size_t>(std::max(0, params.max_aligned_pairs));
  for (const Candidate& c : candidates) {
    if (pairs.size() >= max_pairs) break;
    if (taken1[c.first] || taken2[c.second]) continue;
    taken1[c.first] = taken2[c.second] = true;
    pairs.push_back({c.first, c.second});
  }
  return pairs;
}

// Each slot from either parent with probability 1/2.
void mix_slots(const std::vector<Protein>& a, const std::vector<Protein>& b,
               std::vector<Protein>& out, RandomStream& rng) {
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(rng.bernoulli(0.5) ? a[i] : b[i]);
}

}  // namespace

std::vector<std::size_t> regulatory_name_order(std::size_t count) {
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [](std::size_t a, std::size_t b) {
    return std::to_string(a) < std::to_string(b);  // "r" + index, compared as text
  });
  return order;
}

double protein_distance(AlignmentRule rule, const Protein& a, const Protein& b) {
  const int did = std::abs(a.id - b.id), denh = std::abs(a.enh - b.enh),
            dinh = std::abs(a.inh - b.inh);
  if (rule == AlignmentRule::paper)
    return (0.75 * did + 0.125 * denh + 0.125 * dinh) / kTagPrecision;
  const double squared = static_cast<double>(did * did + denh * denh + dinh * dinh);
  return std::sqrt(squared) / std::sqrt(3.0 * kTagPrecision * kTagPrecision);
}

std::vector<AlignedPair> align_regulatory(const Genome& parent1, const Genome& parent2,
                                          const EvolutionParams& params, RandomStream& rng) {
  if (params.alignment == AlignmentRule::paper)
    return align_greedy_in_random_order(parent1.regulatory, parent2.regulatory, params, rng);
  return align_globally_closest_first(parent1.regulatory, parent2.regulatory, params);
}

Genome crossover(const Genome& parent1, const Genome& parent2, const EvolutionParams& params,
                 RandomStream& rng) {
  if (parent1.inputs.size() != parent2.inputs.size() ||
      parent1.outputs.size() != parent2.outputs.size())
    throw std::invalid_argument("crossover of genomes with different input or output counts");

  Genome child;
  child.beta = rng.bernoulli(0.5) ? parent1.beta : parent2.beta;
  child.delta = rng.bernoulli(0.5) ? parent1.delta : parent2.delta;
  mix_slots(parent1.inputs, parent2.inputs, child.inputs, rng);
  mix_slots(parent1.outputs, parent2.outputs, child.outputs, rng);

  const std::vector<AlignedPair> pairs = align_regulatory(parent1, parent2, params, rng);
  const auto cap = static_cast<std::size_t>(std::max(0, params.regulatory_cap));
  auto below_cap = [&] { return child.regulatory.size() < cap; };

  std::vector<bool> paired1(parent1.regulatory.size(), false),
      paired2(parent2.regulatory.size(), false);
  for (const AlignedPair& pair : pairs) {
    paired1[pair.first] = paired2[pair.second] = true;
    if (!below_cap()) continue;
    child.regulatory.push_back(rng.bernoulli(0.5) ? parent1.regulatory[pair.first]
                                                  : parent2.regulatory[pair.second]);
  }
  // The 2016 code appended the unpaired proteins in the order of their names.
  const bool by_name = params.alignment == AlignmentRule::original_2016;
  auto keep_unpaired = [&](const std::vector<Protein>& list, const std::vector<bool>& paired) {
    std::vector<std::size_t> order = regulatory_name_order(list.size());
    if (!by_name) std::sort(order.begin(), order.end());
    for (std::size_t i : order)
      if (!paired[i] && below_cap() && rng.bernoulli(params.unaligned_keep))
        child.regulatory.push_back(list[i]);
  };
  keep_unpaired(parent1.regulatory, paired1);
  keep_unpaired(parent2.regulatory, paired2);
  return child;
}

}  // namespace benthic
