// The whole state of the world after every step, hashed bit for bit, against golden values:
// every array of CellStore and CellBiology, every field of every contact, the GRN
// concentrations and the sources' contents. A speed-up of the engine must leave every one of
// these hashes unchanged; a change of the model changes them, and then the commit must say so
// (stored results of earlier versions no longer replay bit for bit).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <type_traits>
#include <vector>

#include "engine/core/random.hpp"
#include "engine/grn/random_genome.hpp"
#include "engine/world/world.hpp"

namespace benthic {
namespace {

// Contact has no padding: its bytes are its fields.
static_assert(sizeof(Contact) == 2 * sizeof(std::uint32_t) + 19 * sizeof(double));

class StateHash {
 public:
  template <class T>
  void add_array(const std::vector<T>& values) {
    // Plain values (Eigen's fixed-size vectors and quaternions are arrays of doubles, and no
    // element type has padding), so their bytes are their bits.
    static_assert(std::is_standard_layout_v<T>);
    add_bytes(values.data(), values.size() * sizeof(T));
  }
  void add_bytes(const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    h_ = hash_combine(h_, bytes);
    std::size_t k = 0;
    for (; k + 8 <= bytes; k += 8) {
      std::uint64_t word;
      std::memcpy(&word, p + k, 8);
      h_ = hash_combine(h_, word);
    }
    for (; k < bytes; ++k) h_ = hash_combine(h_, p[k]);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0;
};

// The state as the goldens were made: every array that WorldState::for_each_array visits, but of
// the sources only their contents (nothing else of a source changes) and of the concentrations
// nothing when there are no cells; then the clock.
void add_state(StateHash& h, const WorldState& state) {
  WorldState copy = state;  // for_each_array visits mutable arrays: hash a copy
  copy.for_each_array([&]<class Array>(const Array& array) {
    if constexpr (std::is_same_v<Array, std::vector<NutrientSource>>) {
      for (const NutrientSource& s : array) h.add_bytes(&s.content, sizeof s.content);
    } else if constexpr (std::is_same_v<Array, std::span<double>>) {
      if (!array.empty()) h.add_bytes(array.data(), array.size_bytes());
    } else {
      h.add_array(array);
    }
  });
  h.add_bytes(&state.clock, sizeof state.clock);
}

struct Trajectory {
  std::uint64_t hash;
  int steps;
  std::size_t max_cells;
};

// Steps until the organism dies out, passes `cell_cap` cells or `step_cap` steps; with
// `fresh_scratch_every` = K > 0, the scratch is thrown away before every K-th step.
Trajectory run(const WorldParams& params, const Genome& genome, std::size_t cell_cap, int step_cap,
               int fresh_scratch_every = 0) {
  World world(params, genome);
  StateHash h;
  std::size_t max_cells = world.cell_count();
  while (world.cell_count() > 0 && world.cell_count() <= cell_cap && world.steps() < step_cap) {
    if (fresh_scratch_every > 0 && world.steps() % fresh_scratch_every == 0)
      world.scratch = WorldScratch(world.model);
    world.step();
    add_state(h, world.state);
    max_cells = std::max(max_cells, world.cell_count());
  }
  return {h.value(), world.steps(), max_cells};
}

Genome drawn_genome(int draw, const GrnParams& grn, const RandomGenomeShape& shape) {
  RandomStream stream(1, Purpose::test);
  Genome genome;
  for (int i = 0; i <= draw; ++i) genome = random_genome(grn, shape, stream);
  return genome;
}

struct Case {
  const char* name;
  Preset preset;
  int draw;        // of RandomStream(1, Purpose::test), as in simulate_test.cpp
  int regulatory;  // regulatory proteins of the drawn genome
  std::size_t cell_cap;
  int step_cap;
  std::uint64_t golden;
  NoiseKeying keying = NoiseKeying::birth_position;
};

// Draw 31 of the paper shape is tests/data/genomes/grower_thousand.json, draw 95
// grower_hundred.json; the others are ordinary generation-0 genomes, with and without
// regulatory proteins, in both presets (the growers among the first 120 draws of each shape;
// original-2016 draw 215 is the largest of its first 400 under the 2016 noise). Two cases use
// world.noise_keying = "genome", the others the default birth_position.
//
// Model revision 2 (the 2016 noise, anchors slid to hit - reach, the 2016 daughter membrane)
// changed every hash.
constexpr Case kCases[] = {
    {"grower_thousand", Preset::paper, 31, 0, 1000, 100000, 0x65c41aebf158569aULL},
    {"grower_hundred", Preset::paper, 95, 0, 1000, 100000, 0xafcbddaec12c6349ULL},
    {"paper_draw_3", Preset::paper, 3, 0, 1000, 3000, 0xf0c049bc30ad3755ULL},
    {"paper_draw_34_to_300_cells", Preset::paper, 34, 0, 300, 100000, 0x4460da08bca8a7fcULL},
    {"paper_draw_7_regulatory", Preset::paper, 7, 6, 1000, 3000, 0xb23a6a800853b4e3ULL},
    {"paper_draw_9_regulatory", Preset::paper, 9, 6, 1000, 3000, 0xc89b9f4cb2209709ULL},
    {"paper_draw_108_regulatory_to_200", Preset::paper, 108, 6, 200, 4000, 0xdb1005f8092812c9ULL},
    {"original_2016_draw_215", Preset::original_2016, 215, 1, 1000, 4000, 0x631cf828b084f398ULL},
    {"original_2016_draw_47_genome_noise", Preset::original_2016, 47, 1, 200, 4000,
     0xa3c2d58bad948a8fULL, NoiseKeying::genome},
    {"paper_draw_34_genome_noise_to_300", Preset::paper, 34, 0, 300, 100000, 0xf8c091fe062a6f38ULL,
     NoiseKeying::genome},
    {"original_2016_draw_52", Preset::original_2016, 52, 1, 1000, 3000, 0x1fc20242586cc5bdULL},
    {"original_2016_draw_5", Preset::original_2016, 5, 1, 300, 3000, 0xf258a46be91d7f22ULL},
};

Trajectory run_case(const Case& c, int fresh_scratch_every = 0) {
  WorldParams params = world_params(c.preset);
  params.simulation.noise_keying = c.keying;
  RandomGenomeShape shape;
  shape.regulatory = c.regulatory;
  const Genome genome = drawn_genome(c.draw, params.grn, shape);
  return run(params, genome, c.cell_cap, c.step_cap, fresh_scratch_every);
}

TEST(WorldStateGolden, EveryStepOfEveryCaseHasItsGoldenHash) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const Trajectory t = run_case(c);
    std::printf("%-32s steps %6d  max cells %5zu  hash 0x%016llxULL\n", c.name, t.steps,
                t.max_cells, static_cast<unsigned long long>(t.hash));
    EXPECT_EQ(t.hash, c.golden);
  }
}

// The scratch holds nothing the results depend on: thrown away every 7 steps (at every phase of
// the morphogen refresh and of the contact search's rebuilds), every hash is the same.
TEST(WorldStateGolden, AFreshScratchEverySevenStepsChangesNoHash) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    EXPECT_EQ(run_case(c, 7).hash, c.golden);
  }
}

}  // namespace
}  // namespace benthic
