// What a reading child sends back (io/store/isolated_read.hpp) is what it read: every type the
// store's readers return makes the trip through a real child with every field set to a value
// that is not its default, so a field missing from a serialize() (io/serialization.hpp,
// io/store/stored_serialization.hpp) fails here.
#include "io/store/isolated_read.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "io/store_testing.hpp"

namespace benthic {
namespace {

// `value` sent back by a reading child.
template <class T>
T through_a_child(const T& value) {
  return read_isolated<T>("x.h5", [&] { return value; });
}

Individual sample_individual(std::uint64_t id) {
  Individual i;
  i.id = GenomeId{id};
  i.genome.inputs = {{1, 2, 3}, {4, 5, 6}};
  i.genome.outputs = {{7, 8, 9}};
  i.genome.regulatory = {{10, 11, 12}};
  i.genome.beta = std::nextafter(0.5, 1.0);
  i.genome.delta = 1.75;
  i.parents = {GenomeId{id - 1}, GenomeId{(std::uint64_t{1} << 63) + 3}};
  i.made_by = Operator::crossover_mutation;
  i.needs_evaluation = false;
  i.result_source = GenomeId{id - 2};
  i.evaluation = {
      41.5, {0.25, -0.0, std::numeric_limits<double>::infinity()}, true, "explode", 3.5};
  i.novelty = 0.125;
  return i;
}

NoveltyArchive sample_archive() {
  NoveltyArchive archive;
  for (int e = 0; e < 70; ++e)  // more than a block of entries
    archive.add(std::vector<double>{e * 0.5, -e * 1.0, 7.0}, GenomeId{100u + e}, e / 3);
  return archive;
}

void expect_same_archive(const NoveltyArchive& a, const NoveltyArchive& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.dimension(), b.dimension());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.entry(i).genome, b.entry(i).genome) << i;
    EXPECT_EQ(a.entry(i).generation, b.entry(i).generation) << i;
    EXPECT_TRUE(std::equal(a.entry(i).descriptor.begin(), a.entry(i).descriptor.end(),
                           b.entry(i).descriptor.begin(), b.entry(i).descriptor.end()))
        << i;
  }
}

void expect_same_spec(const RunSpec& a, const RunSpec& b) {
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.condition, b.condition);
  EXPECT_EQ(a.seed, b.seed);
}

const h5::Provenance kProvenance{"benthic 9.9", "node-17", 33, "2026-12-25T10:00:00Z"};

TEST(IsolatedRead, ACheckpointComesBackWhole) {
  Checkpoint c;
  c.spec = {7, "nm2", 123456789012345ull};
  c.state.generation = 12;
  c.state.population = {sample_individual(50), sample_individual(51)};
  c.state.archive = sample_archive();
  c.state.next_id = GenomeId{52};
  c.job_json = R"({"experiment":{"name":"x"}})";
  c.descriptor_dimension = 3;
  c.program_version = "benthic 1.2.3";
  const Checkpoint back = through_a_child(c);
  expect_same_spec(back.spec, c.spec);
  EXPECT_EQ(back.state.generation, 12);
  EXPECT_EQ(back.state.population, c.state.population);
  expect_same_archive(back.state.archive, c.state.archive);
  EXPECT_EQ(back.state.next_id, GenomeId{52});
  EXPECT_EQ(back.job_json, c.job_json);
  EXPECT_EQ(back.descriptor_dimension, 3u);
  EXPECT_EQ(back.program_version, "benthic 1.2.3");
}

TEST(IsolatedRead, AnExperimentRecordComesBackWhole) {
  ExperimentRecord r;
  r.name = "escape";
  r.job_json = "{}";
  r.generations = 300;
  r.provenance = kProvenance;
  for (std::size_t i = 0; i < 2; ++i) {
    RunEntry entry;
    entry.spec = {i, i == 0 ? "survival" : "nm1", 1 + i};
    entry.file = "runs/" + entry.spec.name() + ".h5";
    entry.status = i == 0 ? RunStatus::finished : RunStatus::stopped;
    entry.generations_done = 300 - 283 * static_cast<int>(i);
    r.runs.push_back(entry);
  }
  const ExperimentRecord back = through_a_child(r);
  EXPECT_EQ(back.name, "escape");
  EXPECT_EQ(back.job_json, "{}");
  EXPECT_EQ(back.generations, 300);
  EXPECT_EQ(back.provenance, kProvenance);
  EXPECT_EQ(back.runs, r.runs);
}

TEST(IsolatedRead, ATrajectoryComesBackWhole) {
  Trajectory t;
  t.info = {"{\"job\":1}", "{\"genome\":2}", "nm0-3", 44, GenomeId{9}, 41.75, "benthic 1.0"};
  t.interval = 5;
  TrajectoryFrame f;
  f.step = 10;
  f.clock = 0.5;
  f.id = {1, 2};
  f.parent = {-1, 1};
  f.position = {0, 1, 2, 3, 4, 5};
  f.radius = {0.5, 0.25};
  f.light = {1, 0};
  f.nutrient = {0.125, 2};
  f.state = {0, 3};
  t.frames = {f, f};
  t.frames[1].step = 15;
  const Trajectory back = through_a_child(t);
  EXPECT_EQ(back.info, t.info);
  EXPECT_EQ(back.interval, 5);
  ASSERT_EQ(back.frames.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const TrajectoryFrame& a = back.frames[i];
    const TrajectoryFrame& b = t.frames[i];
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.clock, b.clock);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.parent, b.parent);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.light, b.light);
    EXPECT_EQ(a.nutrient, b.nutrient);
    EXPECT_EQ(a.state, b.state);
  }
}

TEST(IsolatedRead, ARunFilesReadsComeBackWhole) {
  RunFileHeader h;
  h.spec = {3, "nm0", 99};
  h.experiment = "e";
  h.job_json = "{\"a\":1}";
  h.descriptor_dimension = 24;
  h.provenance = kProvenance;
  const RunFileHeader back = through_a_child(h);
  expect_same_spec(back.spec, h.spec);
  EXPECT_EQ(back.experiment, "e");
  EXPECT_EQ(back.job_json, h.job_json);
  EXPECT_EQ(back.descriptor_dimension, 24u);
  EXPECT_EQ(back.provenance, kProvenance);

  const GenerationStats stats{4, 41.7, 1, 2, 3, 2.5, 30, 6, 90, 10, 2, 12.5};
  const std::vector<StatisticsRow> rows = {{stats, 1.5, 200, 100}, {stats, 2.5, 300, 100}};
  EXPECT_EQ(through_a_child(rows), rows);
  const std::vector<Individual> population = {sample_individual(7), sample_individual(8)};
  EXPECT_EQ(through_a_child(population), population);
  expect_same_archive(through_a_child(sample_archive()), sample_archive());
  expect_same_archive(through_a_child(NoveltyArchive()), NoveltyArchive());
  EXPECT_EQ(through_a_child(-7), -7);
}

// The child's read runs in the child only: the parent's count stays 0 (io/h5/isolation.hpp).
TEST(IsolatedRead, TheReadRunsInTheChildOnly) {
  int calls = 0;
  const int child = read_isolated<int>("x.h5", [&] {
    ++calls;
    return static_cast<int>(::getpid());
  });
  EXPECT_EQ(calls, 0);
  EXPECT_NE(child, static_cast<int>(::getpid()));
  EXPECT_THAT(test::store_error_of([] {
                read_isolated<int>("x.h5", []() -> int { throw StoreError("x.h5", "", "bad"); });
              }),
              ::testing::HasSubstr("x.h5: bad"));
}

}  // namespace
}  // namespace benthic
