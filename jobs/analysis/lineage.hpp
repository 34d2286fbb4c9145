// The genealogy of a run (every individual of every stored generation and its parents) and the
// ancestry of one genome, for `benthic lineage`: the line of first parents back to generation 0
// as a table, the whole genealogy as GraphML (every parent edge, crossovers included) or Newick
// (the tree of first parents: a crossover child hangs under its first parent).
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "evo/individual.hpp"

namespace benthic {

struct GenealogyNode {
  int generation = 0;
  std::size_t position = 0;  // in its generation's population
  std::uint64_t id = 0;
  std::uint64_t parent_1 = 0, parent_2 = 0;  // 0: none
  Operator made_by = Operator::initial;
  double survival = 0;
  double novelty = 0;
  double cells = -1;  // Nm0's max cells when the run stores Nm0, else -1
  bool reused = false;
};

struct Genealogy {
  std::string run;
  std::string condition;
  std::vector<GenealogyNode> nodes;            // generation by generation, population order
  std::map<std::uint64_t, std::size_t> index;  // id -> node
  const GenealogyNode* find(std::uint64_t id) const;
};

// Reads every stored generation of a run file.
Genealogy read_genealogy(const std::string& run_file);

// The line of first parents from `id` back to generation 0, oldest first.
std::vector<const GenealogyNode*> ancestry(const Genealogy& genealogy, std::uint64_t id);

// The table `benthic lineage` prints (and --csv writes).
void write_ancestry_table(std::ostream& out, const std::vector<const GenealogyNode*>& line);
void write_ancestry_csv(std::ostream& out, const std::vector<const GenealogyNode*>& line);

void write_graphml(std::ostream& out, const Genealogy& genealogy);
void write_newick(std::ostream& out, const Genealogy& genealogy);

}  // namespace benthic
