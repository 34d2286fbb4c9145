// The world of one evaluation (SPEC.md §1, §4, §5): life cycle, energy, step order.
#include "engine/world/world.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <set>

#include "engine/world/energy.hpp"
#include "genomes.hpp"

namespace benthic {
namespace {

struct Death {
  int steps;
  double clock;
  double nutrient_before;
};

Death run_until_dead(const WorldParams& params, const Genome& genome, int limit = 100000) {
  World world(params, genome);
  double nutrient = 0;
  while (world.cell_count() > 0 && world.steps() < limit) {
    nutrient = world.biology().nutrient[0];
    world.step();
  }
  return {world.steps(), world.clock(), nutrient};
}

TEST(World, QuiescentSeedLivesUntilItsLightRunsOut) {
  // SPEC 1: a seed that never divides dies at step 6251 (survival 41.6733, maybe one step
  // later by rounding) with its nutrient still positive (about 0.6 paper, 0.09 original-2016).
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    const WorldParams params = world_params(preset);
    const Death d = run_until_dead(params, test::genome_favouring({Output::q}, params.grn));
    EXPECT_GE(d.steps, 6251) << enum_name(preset);
    EXPECT_LE(d.steps, 6252) << enum_name(preset);
    EXPECT_NEAR(d.clock, 41.7, 0.1);
    EXPECT_GT(d.nutrient_before, 0.0);
    const double expected_nutrient = preset == Preset::paper ? 0.6 : 0.09;
    EXPECT_NEAR(d.nutrient_before, expected_nutrient, 0.1) << enum_name(preset);
  }
}

TEST(World, SeedChoosingApoptosisDiesInTheFirstStep) {
  for (Preset preset : {Preset::paper, Preset::original_2016}) {
    const WorldParams params = world_params(preset);
    const Death d = run_until_dead(params, test::genome_favouring({Output::a}, params.grn));
    EXPECT_EQ(d.steps, 1);
    EXPECT_DOUBLE_EQ(d.clock, params.simulation.dt);
  }
}

TEST(World, GrowingSeedDividesAfterDoublingItsVolume) {
  const WorldParams params = world_params(Preset::paper);
  World world(params, test::genome_favouring({Output::dn}, params.grn));
  int first_division = 0;
  double light_before = 0;
  while (world.steps() < 2000 && world.cell_count() == 1) {
    light_before = world.biology().light[0];
    world.step();
    if (world.cell_count() == 2) first_division = world.steps();
  }
  ASSERT_GT(first_division, 0);
  // Doubling takes about 2.9 time units (430 steps) at the mean growth rate.
  EXPECT_NEAR(first_division * params.simulation.dt, 2.9, 0.6);
  // Division halves the energies: in the mud (no light to absorb) the light is conserved.
  const auto& bio = world.biology();
  EXPECT_EQ(bio.light[0] + bio.light[1], light_before);
  EXPECT_EQ(bio.light[0], bio.light[1]);
  EXPECT_EQ(bio.parent[1], world.cells().id[0]);
  EXPECT_EQ(bio.age[1], 0.0);
  EXPECT_GT(bio.age[0], 2.0);
  // The daughter starts overlapping her mother along the axis: 1.1 x 40 apart at most.
  EXPECT_NEAR((world.cells().position[0] - world.cells().position[1]).norm(), 44.0, 1e-9);
}

TEST(Energy, CellToCellExchangeConservesTheTotal) {
  WorldParams params = world_params(Preset::paper);
  CellBiology bio;
  RandomStream rng(1, Purpose::test);
  for (int i = 0; i < 6; ++i)
    bio.add(kNoCell, rng.uniform(0, 2), rng.uniform(-0.1, 2), CellNoise());
  std::vector<Contact> contacts;
  for (std::uint32_t a = 0; a < 6; ++a)
    for (std::uint32_t b = a + 1; b < 6; b += 2) {
      Contact c;
      c.a = a, c.b = b, c.alpha = (a + b) % 3 ? 1.0 : 0.05;  // some are not real adhesions
      c.adhesion_area = 500 + 100 * a, c.distance = 60 + b;
      contacts.push_back(c);
    }
  const double light = std::accumulate(bio.light.begin(), bio.light.end(), 0.0);
  const double nutrient = std::accumulate(bio.nutrient.begin(), bio.nutrient.end(), 0.0);
  const auto before = bio.light;
  for (int i = 0; i < 100; ++i) exchange_energy(params, contacts, bio);
  EXPECT_NEAR(std::accumulate(bio.light.begin(), bio.light.end(), 0.0), light, 1e-14);
  EXPECT_NEAR(std::accumulate(bio.nutrient.begin(), bio.nutrient.end(), 0.0), nutrient, 1e-14);
  EXPECT_NE(bio.light, before);
  // Energy flows down the gradient: the spread of levels shrinks.
  const auto [lo, hi] = std::minmax_element(bio.light.begin(), bio.light.end());
  const auto [lo0, hi0] = std::minmax_element(before.begin(), before.end());
  EXPECT_LT(*hi - *lo, *hi0 - *lo0);
}

TEST(Energy, SourceLosesExactlyWhatTheCellGains) {
  WorldParams params = world_params(Preset::paper);
  CellStore cells;
  cells.add(CellId{0}, params.simulation.seed_position, 1.0, params);
  CellBiology bio;
  bio.add(kNoCell, 0.5, 0.15, CellNoise());
  auto sources = generate_nutrient_sources(params);
  const double total_before =
      bio.nutrient[0] +
      std::accumulate(sources.begin(), sources.end(), 0.0,
                      [](double s, const NutrientSource& x) { return s + x.content; });
  for (int i = 0; i < 50; ++i) absorb_energy(params, cells, bio, sources);
  const double total_after =
      bio.nutrient[0] +
      std::accumulate(sources.begin(), sources.end(), 0.0,
                      [](double s, const NutrientSource& x) { return s + x.content; });
  EXPECT_GT(bio.nutrient[0], 0.15);
  EXPECT_NEAR(total_after, total_before, 1e-12);
  int drained = 0;
  for (const auto& x : sources) drained += x.content < x.initial;
  EXPECT_GT(drained, 0);
}

TEST(Energy, AbsorptionTrustingItsOwnDrainsEqualsComparingEverySource) {
  // A few cells (one group, whose sources are kept from call to call) drift and absorb; with
  // SourceChanges::only_absorption the candidates compare no source, and fresh candidates per
  // call (every source derived anew) must give the same bits.
  const WorldParams params = world_params(Preset::paper);
  CellStore cells;
  CellBiology bio, bio_fresh;
  for (int i = 0; i < 3; ++i) {
    cells.add(CellId{static_cast<std::uint32_t>(i)},
              params.simulation.seed_position + Vec3{30.0 * i, -20.0 * i, 0}, 1.0, params);
    bio.add(kNoCell, 0.5, 0.01, CellNoise());
    bio_fresh.add(kNoCell, 0.5, 0.01, CellNoise());
  }
  auto sources = generate_nutrient_sources(params);
  auto sources_fresh = sources;
  AbsorptionCandidates candidates;
  std::set<std::uint32_t> drained;
  for (int step = 0; step < 300; ++step) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      cells.position[i] += Vec3{step % 40 == 0 ? 50.0 : 0.5, -0.3, 0.2 * static_cast<double>(i)};
      bio.nutrient[i] = bio_fresh.nutrient[i] = 0.01 * (step % 5);  // keeps them absorbing
    }
    absorb_energy(params, cells, bio, sources, candidates, SourceChanges::only_absorption);
    absorb_energy(params, cells, bio_fresh, sources_fresh);
    const std::span<const std::uint32_t> just_drained = candidates.drained();
    drained.insert(just_drained.begin(), just_drained.end());
    for (std::size_t i = 0; i < cells.size(); ++i)
      ASSERT_EQ(bio.nutrient[i], bio_fresh.nutrient[i]) << "step " << step << ", cell " << i;
    for (std::size_t k = 0; k < sources.size(); ++k)
      ASSERT_EQ(sources[k].content, sources_fresh[k].content) << "step " << step;
  }
  EXPECT_GT(drained.size(), 3u);
  for (std::size_t k = 0; k < sources.size(); ++k)
    EXPECT_EQ(drained.count(static_cast<std::uint32_t>(k)) > 0,
              sources[k].content != sources[k].initial);
}

}  // namespace
}  // namespace benthic
