// Everything a user analyses is readable with /usr/bin/python3 and h5py alone, as
// docs/hdf5-schema.md describes it: runs a tiny job with the built executable, then
// tests/jobs/h5py_schema_test.py on its output directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "io/store_testing.hpp"

namespace benthic {
namespace {

constexpr const char* kPython = "/usr/bin/python3";

// A path as one shell word (the test's paths hold no quote).
std::string shell_quoted(const std::filesystem::path& path) {
  std::string word = "'";
  word += path.string();
  word += "'";
  return word;
}

TEST(H5pySchema, AFreshExperimentReadsWithH5pyAsDocumented) {
  if (std::system((std::string(kPython) + " -c 'import h5py, numpy' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << kPython << " with h5py and numpy is not available";
  const test::TempDirectory dir;
  std::ofstream(dir / "tiny.toml") << R"(preset = "paper"
[experiment]
name = "schema"
conditions = ["nm1", "survival"]
runs_per_condition = 1
[evolution]
population = 5
generations = 3
[novelty]
k = 2
[world]
duration = 12.0
max_cells = 20
[output]
trajectory_every = 2
frame_interval = 100
checkpoints_kept = 2
)";
  std::ostringstream run, check;
  run << BENTHIC_BINARY_DIR << "/jobs/benthic run " << shell_quoted(dir / "tiny.toml") << " --out "
      << shell_quoted(dir / "out") << " > " << shell_quoted(dir / "run.log") << " 2>&1";
  ASSERT_EQ(std::system(run.str().c_str()), 0) << run.str();
  check << kPython << " " << BENTHIC_SOURCE_DIR << "/tests/jobs/h5py_schema_test.py "
        << shell_quoted(dir / "out") << " > " << shell_quoted(dir / "check.log") << " 2>&1";
  const int status = std::system(check.str().c_str());
  std::ifstream log(dir / "check.log");
  EXPECT_EQ(status, 0) << std::string(std::istreambuf_iterator<char>(log), {});
}

}  // namespace
}  // namespace benthic
