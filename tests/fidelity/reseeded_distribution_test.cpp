// The 2016 program's outcomes over other draws (tests/data/reference-2016/reseeded_outcomes.csv:
// each dividing genome with its stem cell's generator seeded 1 to 10, its daughters' generators
// seeded from their birth positions as in the default run) against benthic under
// `original-2016` over noise seeds 1 to 10 reseeding the seed cell alone, as those runs did
// (`world.noise_seed_scope = seed_cell`; reseeding every cell is another distribution: cap1010
// reaches the light again in 27 % of 180 draws that way, 42 % this way): two-sided Mann-Whitney
// on the survival times and on the largest cell counts, which must not tell the two programs
// apart. Six genomes are six tests: each p-value is adjusted by Holm's method over the family
// and must stay >= 0.05; the raw p-values are printed (and
// reported in docs/reproduction.md). Constants are never tuned to pass it: a genome that fails
// points to a rule that still differs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/world/simulate.hpp"
#include "evo/generation_stats.hpp"
#include "io/genome/genome_file.hpp"
#include "jobs/analysis/statistics.hpp"

namespace benthic {
namespace {

const std::string kReference = std::string(BENTHIC_SOURCE_DIR) + "/tests/data/reference-2016/";

struct Draws {
  std::vector<double> survival, max_cells;
};

std::map<std::string, Draws> reseeded_outcomes() {
  std::ifstream in(kReference + "reseeded_outcomes.csv");
  std::map<std::string, Draws> out;
  std::string line;
  std::getline(in, line);  // genome,stem_seed,survival,steps,max_cells
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string genome, seed, survival, steps, cells;
    std::getline(fields, genome, ','), std::getline(fields, seed, ',');
    std::getline(fields, survival, ','), std::getline(fields, steps, ',');
    std::getline(fields, cells, ',');
    out[genome].survival.push_back(std::stod(survival));
    out[genome].max_cells.push_back(std::stod(cells));
  }
  return out;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return quantile(v, 0.5);
}

TEST(Reseeded2016, SurvivalOverTenDrawsIsIndistinguishableFromThe2016Program) {
  const auto reference = reseeded_outcomes();
  ASSERT_EQ(reference.size(), 6u);
  std::vector<std::string> names;
  std::vector<double> p_survival, p_cells;
  for (const auto& [name, theirs] : reference) {
    WorldParams params = world_params(Preset::original_2016);
    const Genome genome = load_genome(kReference + name + ".dna", params.grn).genome;
    Draws ours;
    for (int seed = 1; seed <= 10; ++seed) {
      params.simulation.noise_seed = seed;
      params.simulation.noise_seed_scope = NoiseSeedScope::seed_cell;
      const SimulationResult r = simulate(params, genome);
      ours.survival.push_back(r.survival);
      ours.max_cells.push_back(r.max_cells);
    }
    const TestResult survival = mann_whitney_u(ours.survival, theirs.survival);
    const TestResult cells = mann_whitney_u(ours.max_cells, theirs.max_cells);
    std::printf(
        "%-16s survival median benthic %8.3f, 2016 %8.3f, Mann-Whitney p = %.3f; max cells "
        "median %6.1f vs %6.1f, p = %.3f\n",
        name.c_str(), median_of(ours.survival), median_of(theirs.survival), survival.p_value,
        median_of(ours.max_cells), median_of(theirs.max_cells), cells.p_value);
    names.push_back(name);
    p_survival.push_back(survival.p_value);
    p_cells.push_back(cells.p_value);
  }
  const std::vector<double> adjusted = holm_adjust(p_survival), cells = holm_adjust(p_cells);
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::printf("%-16s Holm-adjusted over the six genomes: survival p = %.3f, max cells p = %.3f\n",
                names[i].c_str(), adjusted[i], cells[i]);
    EXPECT_GE(adjusted[i], 0.05) << names[i] << " survival";
    EXPECT_GE(cells[i], 0.05) << names[i] << " max cells";
  }
}

}  // namespace
}  // namespace benthic
