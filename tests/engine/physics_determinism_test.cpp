// Determinism of the physics: a scripted scenario (a few hundred cells, growth, adhesion, solid
// cells, both media) gives the same golden hash of its final state on every run.
#include <gtest/gtest.h>

#include <bit>
#include <cstdio>

#include "engine/core/random.hpp"
#include "scene.hpp"

namespace benthic {
namespace {

std::uint64_t run_scripted_scenario() {
  test::Scene s;
  RandomStream rng(2024, Purpose::test);
  for (int i = 0; i < 300; ++i)
    s.add({rng.uniform(-250, 250), rng.uniform(-200, 200), rng.uniform(-250, 250)});
  for (std::size_t i = 0; i < s.cells.size(); i += 7) s.cells.solid[i] = 1;
  s.settle_contacts();
  for (int step = 0; step < 400; ++step) {
    // A third of the cells grow, as a growing cell does, until twice their volume.
    for (std::size_t i = 0; i < s.cells.size(); i += 3)
      s.cells.set_relative_volume(i, std::min(2.0, s.cells.relative_volume[i] + 0.002), s.params);
    s.step();
  }
  std::uint64_t h = s.contacts.size();
  for (std::size_t i = 0; i < s.cells.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      h = hash_combine(h, std::bit_cast<std::uint64_t>(s.cells.position[i][k]));
      h = hash_combine(h, std::bit_cast<std::uint64_t>(s.cells.velocity[i][k]));
    }
    h = hash_combine(h, std::bit_cast<std::uint64_t>(s.cells.radius[i]));
    h = hash_combine(h, std::bit_cast<std::uint64_t>(s.cells.orientation[i].w()));
  }
  for (const Contact& c : s.contacts) {
    h = hash_combine(h, (std::uint64_t{c.a} << 32) | c.b);
    h = hash_combine(h, std::bit_cast<std::uint64_t>(c.anchor_depth_a));
  }
  return h;
}

TEST(PhysicsDeterminism, ScriptedScenarioHasItsGoldenHash) {
  const std::uint64_t first = run_scripted_scenario();
  EXPECT_EQ(first, run_scripted_scenario());
  // The golden value: update it only for an intended change of the model, and say so in the
  // commit message (stored results of earlier versions will no longer replay bit for bit).
  constexpr std::uint64_t kGolden =
      0x60636feff71129ecULL;  // model revision 2: anchors slide to hit - reach
  std::printf("scripted scenario hash: 0x%016llx\n", static_cast<unsigned long long>(first));
  EXPECT_EQ(first, kGolden);
}

}  // namespace
}  // namespace benthic
