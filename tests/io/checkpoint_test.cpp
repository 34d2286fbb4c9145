// Checkpoints: a run's state round trips exactly (checkpoint -> state -> checkpoint), only the
// newest are kept, and a damaged newest checkpoint is reported and the previous one used.
#include "io/store/checkpoint.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/h5/attribute.hpp"
#include "io/h5/checksum.hpp"
#include "io/h5/file.hpp"
#include "io/store_testing.hpp"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::SizeIs;

constexpr std::size_t kDimension = 10;

// A state as breeding leaves it: elites and reused children evaluated, the others not.
Checkpoint sample_checkpoint(int generation) {
  Checkpoint c;
  c.spec = {3, "nm1", 9};
  c.state.generation = generation;
  c.state.population = test::sample_population(50, 6, kDimension, true);
  const std::vector<Individual> bred = test::sample_population(56, 5, kDimension, false);
  c.state.population.insert(c.state.population.end(), bred.begin(), bred.end());
  test::grow_archive(c.state.archive, 4, kDimension, generation - 1);
  c.state.next_id = GenomeId{61};
  c.job_json = R"({"experiment": {"name": "x"}})";
  c.descriptor_dimension = kDimension;
  c.program_version = "0.1.0";
  return c;
}

void expect_same(const Checkpoint& a, const Checkpoint& b) {
  EXPECT_EQ(a.spec.name(), b.spec.name());
  EXPECT_EQ(a.spec.index, b.spec.index);
  EXPECT_EQ(a.state.generation, b.state.generation);
  EXPECT_EQ(a.state.population, b.state.population);
  EXPECT_EQ(a.state.next_id, b.state.next_id);
  test::expect_same_archive(a.state.archive, b.state.archive);
  EXPECT_EQ(a.job_json, b.job_json);
  EXPECT_EQ(a.descriptor_dimension, b.descriptor_dimension);
}

TEST(Checkpoint, StateRoundTripsExactlyAndWritesTheSameContentAgain) {
  const test::TempDirectory dir;
  const Checkpoint original = sample_checkpoint(7);
  write_checkpoint(dir / "a.ckpt.h5", original.content());
  const Checkpoint read = read_checkpoint(dir / "a.ckpt.h5");
  expect_same(read, original);
  // Unevaluated members come back without a descriptor, evaluated ones with theirs.
  EXPECT_TRUE(read.state.population.back().evaluation.descriptor.empty());
  EXPECT_THAT(read.state.population.front().evaluation.descriptor, SizeIs(kDimension));
  write_checkpoint(dir / "b.ckpt.h5", read.content());
  EXPECT_EQ(h5::content_digests(h5::File::open(dir / "a.ckpt.h5", h5::Access::read_only)),
            h5::content_digests(h5::File::open(dir / "b.ckpt.h5", h5::Access::read_only)));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.ckpt.h5.tmp"));
}

TEST(Checkpoint, OnlyTheNewestAreKept) {
  const test::TempDirectory dir;
  for (int g = 1; g <= 5; ++g) save_checkpoint(dir / "run", sample_checkpoint(g).content(), 3);
  std::vector<int> kept;
  for (const CheckpointFile& f : list_checkpoints(dir / "run")) kept.push_back(f.generation);
  EXPECT_THAT(kept, ElementsAre(3, 4, 5));
  EXPECT_EQ(checkpoint_path(dir / "run", 4).filename(), "gen-00004.ckpt.h5");
}

TEST(Checkpoint, ATruncatedNewestIsReportedAndThePreviousOneUsed) {
  const test::TempDirectory dir;
  for (int g = 1; g <= 3; ++g) save_checkpoint(dir / "run", sample_checkpoint(g).content(), 3);
  const auto newest = checkpoint_path(dir / "run", 3);
  test::truncate_file(newest, std::filesystem::file_size(newest) / 2);
  const CheckpointSearch search = find_newest_checkpoint(dir / "run");
  ASSERT_TRUE(search.checkpoint);
  EXPECT_EQ(search.checkpoint->state.generation, 2);
  expect_same(*search.checkpoint, sample_checkpoint(2));
  ASSERT_THAT(search.warnings, SizeIs(1));
  EXPECT_THAT(search.warnings[0], AllOf(HasSubstr("gen-00003.ckpt.h5"), HasSubstr("damaged")));
}

TEST(Checkpoint, ChangedContentFailsTheChecksum) {
  const test::TempDirectory dir;
  const auto path = dir / "c.ckpt.h5";
  write_checkpoint(path, sample_checkpoint(4).content());
  {
    // A value changed behind the checkpoint's back (as a flipped bit the HDF5 checks miss).
    const h5::File file = h5::File::open(path, h5::Access::read_write);
    const h5::Dataset survival = file.open_group("individuals").open_dataset("survival");
    const double changed = 12.5;
    survival.write_rows(0, std::span<const double>(&changed, 1));
  }
  EXPECT_THAT(test::store_error_of([&] { read_checkpoint(path); }),
              AllOf(HasSubstr("c.ckpt.h5"), HasSubstr("checksum")));
}

TEST(Checkpoint, FlippedBytesAnywhereAreNeverReadSilently) {
  const test::TempDirectory dir;
  const auto path = dir / "c.ckpt.h5";
  write_checkpoint(path, sample_checkpoint(4).content());
  const auto size = std::filesystem::file_size(path);
  const Checkpoint original = read_checkpoint(path);
  int detected = 0, harmless = 0;
  for (std::uintmax_t offset = 0; offset < size; offset += size / 97 + 1) {
    const auto damaged = dir / "damaged.ckpt.h5";
    std::filesystem::copy_file(path, damaged, std::filesystem::copy_options::overwrite_existing);
    test::flip_byte(damaged, offset);
    try {
      const Checkpoint read = read_checkpoint(damaged);
      // A byte in unused space (free space, padding) may change nothing; then nothing changed.
      expect_same(read, original);
      ++harmless;
    } catch (const StoreError& e) {
      EXPECT_THAT(e.what(), HasSubstr("damaged.ckpt.h5"));
      ++detected;
    }
  }
  EXPECT_GT(detected, harmless);
}

TEST(Checkpoint, NewerThanTheRunFileOrForeignFilesAreNotUsed) {
  const test::TempDirectory dir;
  for (int g = 1; g <= 3; ++g) save_checkpoint(dir / "run", sample_checkpoint(g).content(), 3);
  EXPECT_EQ(find_newest_checkpoint(dir / "run", 2).checkpoint->state.generation, 2);
  EXPECT_FALSE(find_newest_checkpoint(dir / "none").checkpoint);
  h5::File::create(dir / "run" / "gen-00009.ckpt.h5").close();
  const CheckpointSearch search = find_newest_checkpoint(dir / "run");
  EXPECT_EQ(search.checkpoint->state.generation, 3);
  EXPECT_THAT(search.warnings, ElementsAre(HasSubstr("not one of benthic's")));
}

}  // namespace
}  // namespace benthic
