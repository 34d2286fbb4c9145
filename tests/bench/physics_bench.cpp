// Benchmarks of the cell mechanics (issue "Engine: mechanics"): ns per cell-step.
//   contact-only: a relaxed packed ball of N cells in water (no adhesion: solid cells);
//   full physics: contacts, adhesion, volume, both media, cells growing and dividing 1 -> 1024.
#include <benchmark/benchmark.h>

#include <cmath>

#include "engine/core/random.hpp"
#include "engine/core/world_params.hpp"
#include "engine/mechanics/cell_store.hpp"
#include "engine/mechanics/physics.hpp"

namespace benthic {
namespace {

struct Bench {
  WorldParams params = world_params(Preset::paper);
  CellStore cells;
  std::vector<Contact> contacts;
  Physics physics;
  std::uint32_t next_id = 0;
  std::size_t add(const Vec3& p) { return cells.add(CellId{next_id++}, p, 1.0, params); }
};

void packed_ball(Bench& b, int n) {
  b.params.environment.buoyancy = 0;
  const double spacing = 72.0;
  const int side = static_cast<int>(std::ceil(std::cbrt(n))) + 2;
  std::vector<Vec3> points;
  for (int x = -side; x <= side; ++x)
    for (int y = -side; y <= side; ++y)
      for (int z = -side; z <= side; ++z)
        points.emplace_back(x * spacing, y * spacing, z * spacing);
  std::sort(points.begin(), points.end(),
            [](const Vec3& p, const Vec3& q) { return p.squaredNorm() < q.squaredNorm(); });
  for (int i = 0; i < n; ++i) b.add(points[i] + Vec3(0, 2000, 0));
  b.cells.solid.assign(b.cells.size(), 1);
  b.physics.find_new_contacts(b.params, b.cells, b.contacts);
  for (int i = 0; i < 300; ++i) b.physics.step(b.params, b.cells, b.contacts);  // relax
}

void BM_ContactOnlyPackedBall(benchmark::State& state) {
  Bench b;
  packed_ball(b, static_cast<int>(state.range(0)));
  for (auto _ : state) b.physics.step(b.params, b.cells, b.contacts);
  const double cell_steps = static_cast<double>(state.iterations()) * b.cells.size();
  state.counters["ns_per_cell_step"] = benchmark::Counter(
      cell_steps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cell_steps_per_s"] = benchmark::Counter(cell_steps, benchmark::Counter::kIsRate);
  state.counters["contacts_per_cell"] = static_cast<double>(b.contacts.size()) / b.cells.size();
}
BENCHMARK(BM_ContactOnlyPackedBall)
    ->Arg(8)
    ->Arg(64)
    ->Arg(512)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond);

// Grows every cell at the SPEC's mean rate and divides it at twice its volume along a random
// axis, as the life cycle does, from one seed just below the surface until 1024 cells.
void BM_FullPhysicsGrowingToThousand(benchmark::State& state) {
  double cell_steps = 0;
  for (auto _ : state) {
    Bench b;
    b.add({0, -20, 0});
    RandomStream rng(7, Purpose::test);
    const double growth = b.params.growth.rate_mean * b.params.simulation.dt;
    while (b.cells.size() < 1024) {
      const std::size_t n = b.cells.size();
      for (std::size_t i = 0; i < n; ++i) {
        if (b.cells.relative_volume[i] >= 2.0) {
          Vec3 axis(rng.normal(), rng.normal(), rng.normal());
          axis.normalize();
          b.cells.set_relative_volume(i, 1.0, b.params);
          b.cells.radius[i] = 40;
          b.cells.position[i] -= 4.4 * axis;
          b.add(b.cells.position[i] + 44.0 * axis);
        } else {
          b.cells.set_relative_volume(
              i, b.cells.relative_volume[i] + growth * rng.uniform(0.5, 1.5), b.params);
        }
      }
      b.physics.step(b.params, b.cells, b.contacts);
      cell_steps += static_cast<double>(b.cells.size());
    }
  }
  state.counters["ns_per_cell_step"] = benchmark::Counter(
      cell_steps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cell_steps_per_s"] = benchmark::Counter(cell_steps, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FullPhysicsGrowingToThousand)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace benthic
