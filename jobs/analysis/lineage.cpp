#include "jobs/analysis/lineage.hpp"

#include <cstdio>
#include <stdexcept>

#include "evo/condition.hpp"
#include "io/store/run_file.hpp"
#include "jobs/analysis/stored_runs.hpp"

namespace benthic {

const GenealogyNode* Genealogy::find(std::uint64_t id) const {
  const auto found = index.find(id);
  return found == index.end() ? nullptr : &nodes[found->second];
}

Genealogy read_genealogy(const std::string& run_file) {
  const RunFile file =
      RunFile::open(MirroredRunFile(run_file).readable_copy(), h5::Access::read_only);
  const RunFileHeader header = file.header();
  Genealogy g;
  g.run = header.spec.name();
  g.condition = header.spec.condition;
  // The cell count comes from Nm0, which the runs of some conditions store (the table says which).
  const ConditionRow* condition = find_condition(header.spec.condition);
  const bool nm0 = condition != nullptr && condition->measured == Descriptor::nm0;
  file.for_each_generation([&](int generation, const std::vector<Individual>& population) {
    for (std::size_t k = 0; k < population.size(); ++k) {
      const Individual& ind = population[k];
      GenealogyNode n;
      n.generation = generation;
      n.position = k;
      n.id = value_of(ind.id);
      if (!ind.parents.empty()) n.parent_1 = value_of(ind.parents[0]);
      if (ind.parents.size() > 1) n.parent_2 = value_of(ind.parents[1]);
      n.made_by = ind.made_by;
      n.survival = ind.evaluation.survival;
      n.novelty = ind.novelty;
      n.reused = !ind.needs_evaluation;
      if (nm0 && ind.evaluation.descriptor.size() == Descriptors{}.nm0.size())
        n.cells = ind.evaluation.descriptor[kNm0MaxCells];
      g.index[n.id] = g.nodes.size();
      g.nodes.push_back(n);
    }
  });
  return g;
}

std::vector<const GenealogyNode*> ancestry(const Genealogy& genealogy, std::uint64_t id) {
  std::vector<const GenealogyNode*> line;
  const GenealogyNode* node = genealogy.find(id);
  if (!node)
    throw std::runtime_error("run " + genealogy.run + " has no genome " + std::to_string(id));
  while (node) {
    line.push_back(node);
    node = node->parent_1 ? genealogy.find(node->parent_1) : nullptr;
  }
  return {line.rbegin(), line.rend()};
}

namespace {

std::string cells_text(double cells) {
  return cells < 0 ? "" : exact_number(cells);
}

}  // namespace

void write_ancestry_table(std::ostream& out, const std::vector<const GenealogyNode*>& line) {
  char text[256];
  std::snprintf(text, sizeof text, "%10s %8s %-20s %8s %8s %12s %9s %10s\n", "generation", "id",
                "operator", "parent", "second", "survival", "cells", "novelty");
  out << text;
  for (const GenealogyNode* n : line) {
    const std::string op = std::string(enum_name(n->made_by)) + (n->reused ? " (reused)" : "");
    std::snprintf(text, sizeof text, "%10d %8llu %-20s %8s %8s %12.4f %9s %10.4f\n", n->generation,
                  static_cast<unsigned long long>(n->id), op.c_str(),
                  n->parent_1 ? std::to_string(n->parent_1).c_str() : "-",
                  n->parent_2 ? std::to_string(n->parent_2).c_str() : "-", n->survival,
                  n->cells < 0 ? "-" : cells_text(n->cells).c_str(), n->novelty);
    out << text;
  }
}

void write_ancestry_csv(std::ostream& out, const std::vector<const GenealogyNode*>& line) {
  out << "generation,position,id,operator,reused,parent_1,parent_2,survival,cells,novelty\n";
  for (const GenealogyNode* n : line)
    out << n->generation << ',' << n->position << ',' << n->id << ',' << enum_name(n->made_by)
        << ',' << (n->reused ? 1 : 0) << ',' << n->parent_1 << ',' << n->parent_2 << ','
        << exact_number(n->survival) << ',' << cells_text(n->cells) << ','
        << exact_number(n->novelty) << '\n';
}

void write_graphml(std::ostream& out, const Genealogy& g) {
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"
         "  <key id=\"generation\" for=\"node\" attr.name=\"generation\" attr.type=\"int\"/>\n"
         "  <key id=\"operator\" for=\"node\" attr.name=\"operator\" attr.type=\"string\"/>\n"
         "  <key id=\"survival\" for=\"node\" attr.name=\"survival\" attr.type=\"double\"/>\n"
         "  <key id=\"novelty\" for=\"node\" attr.name=\"novelty\" attr.type=\"double\"/>\n"
         "  <key id=\"cells\" for=\"node\" attr.name=\"cells\" attr.type=\"double\"/>\n"
         "  <key id=\"parent\" for=\"edge\" attr.name=\"parent\" attr.type=\"int\"/>\n"
         "  <graph id=\""
      << g.run << "\" edgedefault=\"directed\">\n";
  for (const GenealogyNode& n : g.nodes) {
    out << "    <node id=\"g" << n.id << "\"><data key=\"generation\">" << n.generation
        << "</data><data key=\"operator\">" << enum_name(n.made_by)
        << "</data><data key=\"survival\">" << exact_number(n.survival)
        << "</data><data key=\"novelty\">" << exact_number(n.novelty) << "</data>";
    if (n.cells >= 0) out << "<data key=\"cells\">" << exact_number(n.cells) << "</data>";
    out << "</node>\n";
  }
  for (const GenealogyNode& n : g.nodes) {
    if (n.parent_1 && g.find(n.parent_1))
      out << "    <edge source=\"g" << n.parent_1 << "\" target=\"g" << n.id
          << "\"><data key=\"parent\">1</data></edge>\n";
    if (n.parent_2 && g.find(n.parent_2))
      out << "    <edge source=\"g" << n.parent_2 << "\" target=\"g" << n.id
          << "\"><data key=\"parent\">2</data></edge>\n";
  }
  out << "  </graph>\n</graphml>\n";
}

void write_newick(std::ostream& out, const Genealogy& g) {
  // Children by first parent; roots are the individuals without a stored first parent.
  std::map<std::uint64_t, std::vector<std::size_t>> children;
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const GenealogyNode& n = g.nodes[i];
    if (n.parent_1 && g.find(n.parent_1))
      children[n.parent_1].push_back(i);
    else
      roots.push_back(i);
  }
  // Iterative post-order, so that a run of thousands of generations does not overflow the stack.
  struct Frame {
    std::size_t node;
    std::size_t next = 0;
  };
  auto write_label = [&](const GenealogyNode& n) {
    out << 'g' << n.id << "_gen" << n.generation << ":1";
  };
  out << '(';
  for (std::size_t r = 0; r < roots.size(); ++r) {
    if (r) out << ',';
    std::vector<Frame> stack{{roots[r]}};
    while (!stack.empty()) {
      Frame& top = stack.back();
      const GenealogyNode& n = g.nodes[top.node];
      const auto found = children.find(n.id);
      const std::size_t count = found == children.end() ? 0 : found->second.size();
      if (top.next < count) {
        out << (top.next == 0 ? "(" : ",");
        const std::size_t child = found->second[top.next++];
        stack.push_back({child});
        continue;
      }
      if (count) out << ')';
      write_label(n);
      stack.pop_back();
    }
  }
  out << ")" << g.run << ";\n";
}

}  // namespace benthic
