// Run files: generations appended and read back exactly (genomes included), truncation that
// leaves a file as if the removed generations had never been written, and damage reported.
#include "io/store/run_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "io/h5/attribute.hpp"
#include "io/h5/checksum.hpp"
#include "io/job/job_file.hpp"
#include "io/store/archive_table.hpp"
#include "io/store/population_table.hpp"
#include "io/store_testing.hpp"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr std::size_t kDimension = 3;
constexpr std::size_t kPopulation = 7;

RunFileHeader header() {
  return {{1, "nm0", 42}, "test", R"({"job": 1})", kDimension, {"0.1.0", "host", 3, "now"}};
}

GenerationStats stats_of(int generation, const std::vector<Individual>& population,
                         const NoveltyArchive& archive, std::size_t added) {
  return generation_stats(generation, population, archive.size(), added);
}

// Generation g of a made-up run: its population and the archive after its scoring.
struct MadeUpRun {
  std::vector<std::vector<Individual>> populations;
  std::vector<NoveltyArchive> archives;
  explicit MadeUpRun(int generations) {
    NoveltyArchive archive;
    for (int g = 0; g < generations; ++g) {
      populations.push_back(test::sample_population(1 + kPopulation * static_cast<std::size_t>(g),
                                                    kPopulation, kDimension, true));
      test::grow_archive(archive, static_cast<std::size_t>(g % 2 + 1), kDimension, g);
      archives.push_back(archive);
    }
  }
  void append(RunFile& file, int g) const {
    const std::size_t added = archives[static_cast<std::size_t>(g)].size() -
                              (g == 0 ? 0 : archives[static_cast<std::size_t>(g) - 1].size());
    file.append_generation(populations[static_cast<std::size_t>(g)],
                           stats_of(g, populations[static_cast<std::size_t>(g)],
                                    archives[static_cast<std::size_t>(g)], added),
                           0.5, archives[static_cast<std::size_t>(g)]);
  }
};

TEST(RunFile, GenerationsReadBackExactlyGenomesIncluded) {
  const test::TempDirectory dir;
  const MadeUpRun made(3);
  {
    RunFile file = RunFile::create(dir / "run.h5", header());
    for (int g = 0; g < 3; ++g) made.append(file, g);
    file.close();
  }
  const RunFile file = RunFile::open(dir / "run.h5", h5::Access::read_only);
  EXPECT_EQ(file.generations_done(), 3);
  const RunFileHeader h = file.header();
  EXPECT_EQ(h.spec.name(), "nm0-42");
  EXPECT_EQ(h.spec.index, 1u);
  EXPECT_EQ(h.job_json, header().job_json);
  EXPECT_EQ(h.provenance, header().provenance);
  for (int g = 0; g < 3; ++g)
    EXPECT_EQ(file.generation(g), made.populations[static_cast<std::size_t>(g)])
        << "generation " << g;
  const std::vector<StatisticsRow> rows = file.statistics();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2].stats, stats_of(2, made.populations[2], made.archives[2], 1));
  EXPECT_EQ(rows[2].first_row, 2 * kPopulation);
  test::expect_same_archive(file.archive(), made.archives[2]);
}

// A file opened for reading is read in child processes only (io/store/isolated_read.hpp): this
// process holds no HDF5 file open, yet every read works; changing it is refused.
TEST(RunFile, AFileOpenedForReadingIsReadInChildrenOnlyAndCannotBeChanged) {
  const test::TempDirectory dir;
  const MadeUpRun made(2);
  {
    RunFile file = RunFile::create(dir / "run.h5", header());
    for (int g = 0; g < 2; ++g) made.append(file, g);
  }
  RunFile file = RunFile::open(dir / "run.h5", h5::Access::read_only);
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE), 0);
  EXPECT_EQ(file.generations_done(), 2);
  EXPECT_EQ(file.generation(1), made.populations[1]);
  EXPECT_EQ(file.header().spec.name(), "nm0-42");
  EXPECT_EQ(file.statistics().size(), 2u);
  test::expect_same_archive(file.archive(), made.archives[1]);
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE), 0);
  // Every generation in order, in blocks of one generation (7 + 7 > 10 rows) or all at once.
  for (const std::uint64_t rows_per_read : {std::uint64_t{10}, RunFile::kRowsPerRead}) {
    std::vector<int> visited;
    file.for_each_generation(
        [&](int g, const std::vector<Individual>& population) {
          visited.push_back(g);
          EXPECT_EQ(population, made.populations[static_cast<std::size_t>(g)]) << g;
        },
        rows_per_read);
    EXPECT_EQ(visited, (std::vector<int>{0, 1}));
  }
  EXPECT_EQ(file.generations(0, 2), made.populations);
  EXPECT_THAT(test::store_error_of([&] { file.generation(2); }),
              HasSubstr("run.h5: /: has no generation 2 (2 done)"));
  EXPECT_THAT(test::store_error_of([&] { file.truncate(1); }),
              HasSubstr("run.h5: cannot be changed: it was opened for reading"));
  EXPECT_THAT(test::store_error_of([&] { made.append(file, 1); }),
              HasSubstr("run.h5: cannot be changed: it was opened for reading"));
}

TEST(RunFile, TruncatingThenAppendingEqualsNeverHavingWrittenTheRemovedGenerations) {
  const test::TempDirectory dir;
  const MadeUpRun made(4);
  const MadeUpRun other(4);
  {
    RunFile straight = RunFile::create(dir / "straight.h5", header());
    for (int g = 0; g < 4; ++g) made.append(straight, g);
    straight.close();
    RunFile resumed = RunFile::create(dir / "resumed.h5", header());
    for (int g = 0; g < 3; ++g) made.append(resumed, g);
    resumed.truncate(1);
    EXPECT_EQ(resumed.generations_done(), 1);
    for (int g = 1; g < 4; ++g) made.append(resumed, g);
    resumed.close();
  }
  const RunFile a = RunFile::open(dir / "straight.h5", h5::Access::read_only);
  const RunFile b = RunFile::open(dir / "resumed.h5", h5::Access::read_only);
  const auto digests_a = h5::content_digests(h5::File::open(a.path(), h5::Access::read_only));
  const auto digests_b = h5::content_digests(h5::File::open(b.path(), h5::Access::read_only));
  EXPECT_EQ(digests_a, digests_b);
}

TEST(RunFile, LeftoversOfAnInterruptedAppendAreRemovedByTheNextOne) {
  const test::TempDirectory dir;
  const MadeUpRun made(2);
  {
    RunFile file = RunFile::create(dir / "run.h5", header());
    made.append(file, 0);
    file.close();
  }
  {
    // As if killed during generation 1's append: its individuals written, not its statistics.
    const h5::File raw = h5::File::open(dir / "run.h5", h5::Access::read_write);
    h5::PopulationTable::open(raw).append(1, made.populations[1]);
  }
  RunFile file = RunFile::open(dir / "run.h5", h5::Access::read_write);
  EXPECT_EQ(file.generations_done(), 1);
  made.append(file, 1);
  EXPECT_EQ(file.generation(1), made.populations[1]);
  EXPECT_EQ(file.statistics().back().first_row, kPopulation);
}

TEST(RunFile, ADescriptorOfTheWrongSizeIsRefusedBeforeAnythingIsWritten) {
  const test::TempDirectory dir;
  RunFile file = RunFile::create(dir / "run.h5", header());
  std::vector<Individual> population = test::sample_population(1, 4, kDimension, true);
  population[2].evaluation.descriptor.push_back(1.0);
  EXPECT_THAT(test::store_error_of([&] {
                file.append_generation(population, generation_stats(0, population, 0, 0), 0,
                                       NoveltyArchive{});
              }),
              AllOf(HasSubstr("genome 3"), HasSubstr("4 values")));
  EXPECT_EQ(file.generations_done(), 0);
  EXPECT_EQ(file.statistics().size(), 0u);
}

TEST(RunFile, DamagedOrForeignFilesAreReportedByName) {
  const test::TempDirectory dir;
  const MadeUpRun made(2);
  {
    RunFile file = RunFile::create(dir / "run.h5", header());
    made.append(file, 0);
    made.append(file, 1);
    file.close();
  }
  std::filesystem::copy_file(dir / "run.h5", dir / "cut.h5");
  test::truncate_file(dir / "cut.h5", std::filesystem::file_size(dir / "cut.h5") * 2 / 3);
  EXPECT_THAT(test::store_error_of([&] { RunFile::open(dir / "cut.h5", h5::Access::read_only); }),
              AllOf(HasSubstr("cut.h5"), HasSubstr("damaged")));

  {
    // An attribute that claims more generations than the tables hold.
    const h5::File raw = h5::File::open(dir / "run.h5", h5::Access::read_write);
    h5::write_attribute(raw, "generations_done", std::int32_t{5});
  }
  EXPECT_THAT(test::store_error_of([&] { RunFile::open(dir / "run.h5", h5::Access::read_only); }),
              AllOf(HasSubstr("run.h5"), HasSubstr("/statistics"), HasSubstr("has 2 rows")));

  h5::File::create(dir / "other.h5").close();
  EXPECT_THAT(test::store_error_of([&] { RunFile::open(dir / "other.h5", h5::Access::read_only); }),
              HasSubstr("not one of benthic's"));
}

// An experiment written by an older benthic: its jobs lack a key added since, whose default
// keeps the old behaviour. The run is still the experiment's own; another value is another job.
TEST(RunFile, AJobWrittenBeforeAKeyExistedIsTheSameJobAsItsReadingNow) {
  const JobParams job;
  nlohmann::json older = nlohmann::json::parse(job_to_json(job));
  ASSERT_TRUE(older["world"].contains("noise_seed_scope"));
  older["world"].erase("noise_seed_scope");
  RunFileHeader stored = header();
  stored.experiment = job.experiment.name;
  stored.job_json = older.dump();
  const RunSpec& spec = stored.spec;
  EXPECT_EQ(run_identity_mismatch(stored, spec, job.experiment.name, job_to_json(job)), "");
  JobParams raised = job;
  raised.evo.evolution.generations += 10;  // what resume may change
  EXPECT_EQ(run_identity_mismatch(stored, spec, job.experiment.name, job_to_json(raised)), "");
  JobParams other = job;
  other.evo.evolution.population += 1;
  EXPECT_THAT(run_identity_mismatch(stored, spec, job.experiment.name, job_to_json(other)),
              HasSubstr("another job"));
  // A newer benthic's key, which this version cannot read, is named with the writer's version.
  nlohmann::json newer = nlohmann::json::parse(job_to_json(job));
  newer["world"]["a_key_of_the_future"] = 1;
  stored.job_json = newer.dump();
  EXPECT_THAT(run_identity_mismatch(stored, spec, job.experiment.name, job_to_json(job)),
              AllOf(HasSubstr("cannot read"), HasSubstr("a_key_of_the_future"),
                    HasSubstr("written by benthic 0.1.0")));
  stored.job_json = "{not json";
  EXPECT_THAT(run_identity_mismatch(stored, spec, job.experiment.name, job_to_json(job)),
              HasSubstr("cannot read"));
}

TEST(MirroredRunFile, AReaderIsSentToTheMirrorOnlyWhileTheRunFileIsChangingAndTheMirrorIsNot) {
  const test::TempDirectory dir;
  const MirroredRunFile copies(dir / "nm0-42.h5");
  copies.create(header());
  const auto marker = [](std::filesystem::path copy) { return copy += ".writing"; };
  const auto touch = [](const std::filesystem::path& path) { std::ofstream{path}; };
  EXPECT_EQ(copies.readable_copy(), copies.path());
  touch(marker(copies.path()));
  EXPECT_EQ(copies.readable_copy(), copies.mirror());
  touch(marker(copies.mirror()));
  EXPECT_EQ(copies.readable_copy(), copies.path()) << "neither is whole: the run file is named";
  std::filesystem::remove(marker(copies.path()));
  EXPECT_EQ(copies.readable_copy(), copies.path());
  copies.finish();
  EXPECT_FALSE(std::filesystem::exists(copies.mirror()));
  touch(marker(copies.path()));
  EXPECT_EQ(copies.readable_copy(), copies.path()) << "no mirror to read";
}

}  // namespace
}  // namespace benthic
