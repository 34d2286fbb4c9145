// benthic under `original-2016` against what the authors' 2016 program computed for its own
// genomes (tests/data/reference-2016/README.md): the exact cases (no random number drawn), the
// test vectors of SPEC.md §8 under the 2016 noise (noise seed 0), and the live-cell traces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/world/simulate.hpp"
#include "engine/world/world.hpp"
#include "io/genome/genome_file.hpp"

namespace benthic {
namespace {

const std::string kReference = std::string(BENTHIC_SOURCE_DIR) + "/tests/data/reference-2016/";

Genome reference_genome(const std::string& name, const WorldParams& params) {
  return load_genome(kReference + name + ".dna", params.grn).genome;
}

// The 2016 program's (step, live cells) after every step where the count changed.
std::vector<std::pair<int, int>> reference_trace(const std::string& name) {
  std::ifstream in(kReference + name + ".cells.txt");
  std::vector<std::pair<int, int>> trace;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    int step = 0, cells = 0;
    fields >> step >> cells;
    trace.emplace_back(step, cells);
  }
  return trace;
}

// benthic's trace in the same form, up to `max_steps`.
std::vector<std::pair<int, int>> benthic_trace(const WorldParams& params, const Genome& genome,
                                               int max_steps) {
  World world(params, genome);
  std::vector<std::pair<int, int>> trace;
  int last = -1;
  while (world.cell_count() > 0 && world.steps() < max_steps &&
         static_cast<int>(world.cell_count()) <= params.simulation.max_cells &&
         world.clock() <= params.simulation.duration) {
    world.step();
    const int cells = static_cast<int>(world.cell_count());
    if (cells != last) trace.emplace_back(world.steps(), cells), last = cells;
  }
  if (trace.empty() || trace.back().first != world.steps())
    trace.emplace_back(world.steps(), static_cast<int>(world.cell_count()));
  return trace;
}

struct FirstDivision {
  int step = 0;
  Vec3 axis = Vec3::Zero();
  Vec3 daughter = Vec3::Zero();
};

FirstDivision first_division(const WorldParams& params, const Genome& genome) {
  World world(params, genome);
  while (world.cell_count() == 1 && world.steps() < 20000) world.step();
  FirstDivision d;
  d.step = world.steps();
  if (world.cell_count() == 2) {
    d.daughter = world.cells().position[1];
    d.axis = (world.cells().position[1] - world.cells().position[0]).normalized();
  }
  return d;
}

TEST(Reference2016, ApoptoticAndQuiescentSeedsAreExact) {
  const WorldParams params = world_params(Preset::original_2016);
  const SimulationResult apoptosis = simulate(params, reference_genome("apoptosis", params));
  EXPECT_EQ(apoptosis.steps, 1);
  EXPECT_NEAR(apoptosis.survival, 0.006667, 1e-6);
  const SimulationResult quiescent = simulate(params, reference_genome("quiescent", params));
  EXPECT_EQ(quiescent.steps, 6251);
  EXPECT_NEAR(quiescent.survival, 41.673333, 1e-6);
  // They draw no random number: every draw gives the same outcome.
  WorldParams other = params;
  other.simulation.noise_seed = 7;
  EXPECT_EQ(simulate(other, reference_genome("quiescent", params)).steps, 6251);
  EXPECT_EQ(simulate(other, reference_genome("apoptosis", params)).steps, 1);
}

TEST(Reference2016, UnderTheSharedDrawRandomGenomesFirstDivideAtStep423AlongOneAxis) {
  // SPEC 8: every genome that divides on a random axis meets the same draw.
  const WorldParams params = world_params(Preset::original_2016);
  for (const char* name : {"two_cells", "four_cells", "eight_cells"}) {
    SCOPED_TRACE(name);
    const FirstDivision d = first_division(params, reference_genome(name, params));
    EXPECT_EQ(d.step, 423);
    EXPECT_NEAR(d.axis.x(), 0.260, 0.0005);
    EXPECT_NEAR(d.axis.y(), 0.949, 0.0005);
    EXPECT_NEAR(d.axis.z(), -0.177, 0.0005);
    EXPECT_NEAR(d.daughter.y(), -22.4, 0.05);
  }
}

TEST(Reference2016, FourCellsLosesItsFirstDaughtersAtStep1236) {
  const WorldParams params = world_params(Preset::original_2016);
  const auto trace = benthic_trace(params, reference_genome("four_cells", params), 1300);
  bool lost = false;
  for (std::size_t i = 1; i < trace.size(); ++i)
    if (trace[i].first == 1236) lost = trace[i].second == trace[i - 1].second - 2;
  EXPECT_TRUE(lost) << "no loss of two cells at step 1236";
}

TEST(Reference2016, AdheringSistersCreepTogetherAsInThe2016Program) {
  // SPEC 3.3: anchors slide to hit - reach, so a resting bond stays stretched and the pair
  // contracts. The 2016 program: 43.66, 41.28, 36.80, 34.42 at steps 450, 600, 1000, 1400.
  const WorldParams params = world_params(Preset::original_2016);
  World world(params, reference_genome("two_cells", params));
  const std::vector<std::pair<int, double>> expected{
      {450, 43.66}, {600, 41.28}, {1000, 36.80}, {1400, 34.42}};
  for (const auto& [step, distance] : expected) {
    while (world.steps() < step) world.step();
    ASSERT_EQ(world.cell_count(), 2u);
    const double d = (world.cells().position[1] - world.cells().position[0]).norm();
    std::printf("step %d: centre distance %.2f (2016 program: %.2f)\n", step, d, distance);
    EXPECT_NEAR(d, distance, 0.5) << "step " << step;
  }
}

TEST(Reference2016, OtherDrawsChangeTheFirstDivision) {
  WorldParams params = world_params(Preset::original_2016);
  const Genome genome = reference_genome("two_cells", params);
  const FirstDivision shared = first_division(params, genome);
  params.simulation.noise_seed = 1;
  const FirstDivision other = first_division(params, genome);
  EXPECT_NE(shared.axis, other.axis);
}

// How far benthic's live-cell trace follows the 2016 program's under the same draw: the number of
// leading (step, cells) changes that agree exactly. Rounding differences (the two programs sum in
// other orders) grow until a division or a death moves by a step; from there the organisms part.
TEST(Reference2016, CellTracesFollowThe2016ProgramUntilRoundingParts) {
  const WorldParams params = world_params(Preset::original_2016);
  struct Expectation {
    const char* name;
    std::size_t at_least;  // leading changes that must agree
  };
  // two_cells, four_cells, eight_cells: their whole trace up to the first death at least.
  for (const Expectation& e :
       {Expectation{"apoptosis", 2}, Expectation{"quiescent", 2}, Expectation{"two_cells", 2},
        Expectation{"four_cells", 5}, Expectation{"eight_cells", 2},
        Expectation{"surv56_102cells", 2}, Expectation{"big384", 2}, Expectation{"cap1010", 2}}) {
    const auto theirs = reference_trace(e.name);
    const auto ours = benthic_trace(params, reference_genome(e.name, params), 80000);
    std::size_t agree = 0;
    while (agree < theirs.size() && agree < ours.size() && theirs[agree] == ours[agree]) ++agree;
    std::printf(
        "%-12s %zu of %zu changes agree; 2016 ends at step %d with %d cells, benthic at "
        "step %d with %d\n",
        e.name, agree, theirs.size(), theirs.back().first, theirs.back().second, ours.back().first,
        ours.back().second);
    EXPECT_GE(agree, std::min(e.at_least, theirs.size())) << e.name;
  }
}

}  // namespace
}  // namespace benthic
