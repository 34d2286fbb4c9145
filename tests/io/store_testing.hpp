// Helpers of the store's tests: a scratch directory removed at the end, and a byte flipped in a
// file to damage it.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/random.hpp"
#include "evo/individual.hpp"
#include "evo/initial_genome.hpp"
#include "evo/novelty.hpp"
#include "io/h5/store_error.hpp"

namespace benthic::test {

// A fresh directory under the system's temporary directory, named after the running test (or
// `name`, outside a test).
class TempDirectory {
 public:
  TempDirectory() : TempDirectory(name_of_running_test()) {}
  explicit TempDirectory(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() /
            ("benthic_" + name + "_" + std::to_string(getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDirectory() { std::filesystem::remove_all(path_); }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  static std::string name_of_running_test() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    return std::string(info->test_suite_name()) + "_" + info->name();
  }
  std::filesystem::path path_;
};

// The message of the StoreError `action` throws ("" when it throws none).
inline std::string store_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const StoreError& e) {
    return e.what();
  }
  return "";
}

// Inverts the byte at `offset` of `file`.
inline void flip_byte(const std::filesystem::path& file, std::uintmax_t offset) {
  std::fstream stream(file, std::ios::in | std::ios::out | std::ios::binary);
  stream.seekg(static_cast<std::streamoff>(offset));
  char byte = 0;
  stream.read(&byte, 1);
  byte = static_cast<char>(~byte);
  stream.seekp(static_cast<std::streamoff>(offset));
  stream.write(&byte, 1);
}

// Cuts `file` to `size` bytes.
inline void truncate_file(const std::filesystem::path& file, std::uintmax_t size) {
  std::filesystem::resize_file(file, size);
}

// A made-up population of `size` individuals numbered from `first_id`, with random genomes
// (some regulatory proteins), every operator and parent count, and — when `evaluated` — made-up
// evaluations with `dimension`-value descriptors, a failure with its reason and reused results.
inline std::vector<Individual> sample_population(std::uint64_t first_id, std::size_t size,
                                                 std::size_t dimension, bool evaluated) {
  EvolutionParams params;
  params.initial_regulatory = 4;
  RandomStream rng(first_id, Purpose::test);
  std::vector<Individual> population(size);
  for (std::size_t i = 0; i < size; ++i) {
    Individual& ind = population[i];
    ind.id = GenomeId{first_id + i};
    ind.genome = initial_genome(9, params, rng);
    for (std::size_t r = 0; r < i % 3; ++r) ind.genome.regulatory.pop_back();
    ind.made_by = static_cast<Operator>(i % 6);
    if (i % 3 >= 1) ind.parents.push_back(GenomeId{first_id > 1 ? first_id - 1 - i % 2 : 1});
    if (i % 3 == 2) ind.parents.push_back(GenomeId{first_id > 2 ? first_id - 2 : 1});
    const bool reused = evaluated && i % 4 == 1;
    ind.needs_evaluation = !reused;
    ind.novelty = evaluated ? rng.uniform() : 0.0;
    if (!evaluated) continue;
    ind.result_source = reused ? ind.parents.front() : ind.id;
    ind.evaluation.survival = 100 * rng.uniform();
    for (std::size_t d = 0; d < dimension; ++d) ind.evaluation.descriptor.push_back(rng.normal());
    ind.evaluation.seconds = rng.uniform();
    if (i % 5 == 4) {
      ind.evaluation.failed = true;
      ind.evaluation.survival = 0;
      ind.evaluation.failure_reason = "numerical-error: radius of cell 3 is NaN";
    }
  }
  return population;
}

// Adds `count` made-up entries of `generation` to `archive`.
inline void grow_archive(NoveltyArchive& archive, std::size_t count, std::size_t dimension,
                         int generation) {
  RandomStream rng(static_cast<std::uint64_t>(generation) + 1000, Purpose::test);
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<double> descriptor(dimension);
    for (double& v : descriptor) v = rng.normal();
    archive.add(descriptor, GenomeId{archive.size() + 1}, generation);
  }
}

// Every entry of two archives is the same (NoveltyArchive has no ==).
inline void expect_same_archive(const NoveltyArchive& a, const NoveltyArchive& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const ArchiveEntry x = a.entry(i), y = b.entry(i);
    EXPECT_EQ(x.genome, y.genome);
    EXPECT_EQ(x.generation, y.generation);
    EXPECT_TRUE(std::equal(x.descriptor.begin(), x.descriptor.end(), y.descriptor.begin(),
                           y.descriptor.end()));
  }
}

}  // namespace benthic::test
