#include "evo/mutation.hpp"

#include <array>

#include "evo/initial_genome.hpp"

namespace benthic {
namespace {

constexpr int kTagsPerProtein = 3;

int& tag(Protein& p, int index) {
  switch (index) {
    case 0:
      return p.id;
    case 1:
      return p.enh;
    default:
      return p.inh;
  }
}

// Inputs, outputs, regulatory: the order in which "the N proteins" are counted.
std::array<std::vector<Protein>*, 3> protein_lists(Genome& g) {
  return {&g.inputs, &g.outputs, &g.regulatory};
}

MutationKind draw_kind(const EvolutionParams& params, RandomStream& rng) {
  const double total = params.delete_weight + params.add_weight + params.modify_weight;
  const double u = rng.uniform() * total;
  if (u < params.delete_weight) return MutationKind::delete_regulatory;
  if (u < params.delete_weight + params.add_weight) return MutationKind::add_regulatory;
  return MutationKind::modify;
}

void delete_random_regulatory(Genome& g, RandomStream& rng) {
  if (g.regulatory.empty()) return;
  const auto victim = static_cast<std::ptrdiff_t>(rng.below(g.regulatory.size()));
  g.regulatory.erase(g.regulatory.begin() + victim);
}

void add_random_regulatory(Genome& g, const EvolutionParams& params, RandomStream& rng) {
  const bool at_cap = static_cast<int>(g.regulatory.size()) >= params.regulatory_cap;
  if (at_cap && params.cap_scope == CapScope::everywhere) return;
  g.regulatory.push_back(random_protein(rng));
}

void modify_one_parameter(Genome& g, const EvolutionParams& params, RandomStream& rng) {
  const std::uint64_t tags = kTagsPerProtein * g.protein_count();
  std::uint64_t chosen = rng.below(tags + 2);
  if (chosen == tags) {
    g.beta = random_coefficient(params, rng);
    return;
  }
  if (chosen == tags + 1) {
    g.delta = random_coefficient(params, rng);
    return;
  }
  for (std::vector<Protein>* list : protein_lists(g)) {
    const std::uint64_t list_tags = kTagsPerProtein * list->size();
    if (chosen < list_tags) {
      Protein& p = (*list)[chosen / kTagsPerProtein];
      tag(p, static_cast<int>(chosen % kTagsPerProtein)) =
          static_cast<int>(rng.between(0, kTagPrecision));
      return;
    }
    chosen -= list_tags;
  }
}

void modify_per_protein(Genome& g, const EvolutionParams& params, RandomStream& rng) {
  const double rate = 3.0 / static_cast<double>(g.protein_count() + 2);
  for (std::vector<Protein>* list : protein_lists(g))
    for (Protein& p : *list) {
      if (!rng.bernoulli(rate)) continue;
      // Four values for three tags: the fourth wrote past the tags in the 2016 build (a no-op).
      const int index = static_cast<int>(rng.below(kTagsPerProtein + 1));
      if (index < kTagsPerProtein) tag(p, index) = static_cast<int>(rng.between(0, kTagPrecision));
    }
  if (rng.bernoulli(rate)) g.beta = random_coefficient(params, rng);
  if (rng.bernoulli(rate)) g.delta = random_coefficient(params, rng);
}

}  // namespace

MutationKind mutate(Genome& genome, const EvolutionParams& params, RandomStream& rng) {
  const MutationKind kind = draw_kind(params, rng);
  switch (kind) {
    case MutationKind::delete_regulatory:
      delete_random_regulatory(genome, rng);
      break;
    case MutationKind::add_regulatory:
      add_random_regulatory(genome, params, rng);
      break;
    case MutationKind::modify:
      if (params.modify == ModifyRule::one_parameter)
        modify_one_parameter(genome, params, rng);
      else
        modify_per_protein(genome, params, rng);
      break;
  }
  return kind;
}

}  // namespace benthic
