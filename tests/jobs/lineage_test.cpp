// `benthic lineage` on a small real experiment: the ancestry is a chain of first parents from
// generation 0 to the chosen genome, the best by default; GraphML holds every individual and an
// edge per stored parent (read back with Python's XML parser); Newick names every individual
// once in balanced parentheses; --plot draws the lineage.
#include "jobs/shared_experiment.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace benthic {
namespace {

namespace fs = std::filesystem;

using test::capture;
using test::kBenthic;

const fs::path& experiment() {
  static const fs::path dir = test::shared_experiment("lineage", [](const fs::path& d) {
    test::run_job(d,
                  "preset = \"paper\"\n[experiment]\nname = \"tiny\"\n"
                  "conditions = [\"nm0\"]\nruns_per_condition = 1\n"
                  "[evolution]\npopulation = 8\ngenerations = 5\n"
                  "[novelty]\nk = 4\n[world]\nduration = 30.0\nmax_cells = 30\n");
  });
  return dir;
}

std::string run_file() {
  return (experiment() / "out" / "runs" / "nm0-1.h5").string();
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) fields.push_back(cell);
    rows.push_back(fields);
  }
  return rows;
}

TEST(Lineage, AncestryIsAChainOfFirstParentsToTheBest) {
  int status = 0;
  const auto rows = csv_rows(capture(kBenthic + " lineage " + run_file() + " --csv", status));
  ASSERT_EQ(status, 0);
  ASSERT_EQ(rows.size(), 6u);  // header + generations 0..4
  EXPECT_EQ(rows[0][0], "generation");
  EXPECT_EQ(rows[1][3], "initial");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][0], std::to_string(r - 1));
    if (r > 1) {
      EXPECT_EQ(rows[r][5], rows[r - 1][2]) << "parent_1 is the previous row's id";
    }
  }
  // The last row is the best of the last generation: the export's highest survival there.
  const auto individuals = csv_rows(
      capture(kBenthic + " export " + run_file() + " --what individuals 2>/dev/null", status));
  double best = -1;
  std::string best_id;
  for (std::size_t r = 1; r < individuals.size(); ++r)
    if (individuals[r][5] == "4" && std::stod(individuals[r][13]) > best)
      best = std::stod(individuals[r][13]), best_id = individuals[r][7];
  EXPECT_EQ(rows.back()[2], best_id);
  // The table form names the operators and the chosen genome.
  const std::string table = capture(kBenthic + " lineage " + run_file(), status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(table.find("lineage of genome " + best_id + " of generation 4"), std::string::npos)
      << table;
  // An older genome, by id.
  const auto older = csv_rows(
      capture(kBenthic + " lineage " + run_file() + " --generation 2 --id " + rows[3][2] + " --csv",
              status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(older.size(), 4u);
}

TEST(Lineage, GraphmlAndNewickHoldTheWholeGenealogy) {
  const fs::path graphml = experiment() / "g.graphml", newick = experiment() / "g.nwk";
  int status = 0;
  capture(kBenthic + " lineage " + run_file() + " --graphml " + graphml.string() + " --newick " +
              newick.string(),
          status);
  ASSERT_EQ(status, 0);
  const std::string check = capture(
      "/usr/bin/python3 -c '"
      "import sys, xml.etree.ElementTree as E, h5py, re\n"
      "ns = {\"g\": \"http://graphml.graphdrawing.org/xmlns\"}\n"
      "graph = E.parse(sys.argv[1]).getroot().find(\"g:graph\", ns)\n"
      "nodes = graph.findall(\"g:node\", ns); edges = graph.findall(\"g:edge\", ns)\n"
      "f = h5py.File(sys.argv[3], \"r\"); p = f[\"individuals/parents\"][:]\n"
      "assert len(nodes) == len(p), (len(nodes), len(p))\n"
      "assert len(edges) == int((p > 0).sum()), (len(edges), (p > 0).sum())\n"
      "text = open(sys.argv[2]).read().strip()\n"
      "assert text.endswith(\";\") and text.count(\"(\") == text.count(\")\")\n"
      "labels = re.findall(r\"g(\\d+)_gen\\d+\", text)\n"
      "assert sorted(map(int, labels)) == sorted(f[\"individuals/id\"][:].tolist())\n"
      "print(\"genealogy ok\", len(nodes), len(edges))' " +
          graphml.string() + " " + newick.string() + " " + run_file() + " 2>&1",
      status);
  EXPECT_EQ(status, 0) << check;
  EXPECT_NE(check.find("genealogy ok 40"), std::string::npos) << check;
}

TEST(Lineage, PlotDrawsTheLineage) {
  const fs::path dir = experiment() / "lineage-plot";
  int status = 0;
  const std::string out =
      capture(kBenthic + " lineage " + run_file() + " --plot " + dir.string() + " 2>&1", status);
  ASSERT_EQ(status, 0) << out;
  std::size_t pictures = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() != ".csv") {
      EXPECT_GT(fs::file_size(entry.path()), 1000u) << entry.path();
      ++pictures;
    }
  EXPECT_EQ(pictures, 3u) << out;
}

}  // namespace
}  // namespace benthic
