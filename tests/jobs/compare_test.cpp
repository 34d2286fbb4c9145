// `benthic compare` on a small real experiment made by the test: the expected structure and
// numbers, the plots, and clear errors for missing or mismatched inputs.
#include "jobs/compare.hpp"
#include "io/store_testing.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace benthic {
namespace {

namespace fs = std::filesystem;

std::string capture(const std::string& command, int& status) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  std::string out;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  status = pclose(pipe.release());
  return out;
}

const std::string kBenthic = BENTHIC_BINARY_DIR "/jobs/benthic";

// One small experiment shared by the tests of this file (made once).
const fs::path& experiment() {
  // Removed when the test program ends.
  static const test::TempDirectory dir("compare_experiment");
  [[maybe_unused]] static const bool made = [](const fs::path& d) {
    std::ofstream(d / "tiny.toml")
        << "preset = \"paper\"\n[experiment]\nname = \"tiny\"\n"
           "conditions = [\"survival\", \"nm0\"]\nruns_per_condition = 3\n"
           "[evolution]\npopulation = 8\ngenerations = 3\n"
           "[novelty]\nk = 4\n[world]\nduration = 15.0\nmax_cells = 30\n";
    int status = 0;
    const std::string out = capture(
        kBenthic + " run " + (d / "tiny.toml").string() + " --out " + (d / "out").string(), status);
    EXPECT_EQ(status, 0) << out;
    return true;
  }(dir.path());
  return dir.path();
}

TEST(Compare, QuartilesAndTestsOfASmallExperiment) {
  const auto runs = load_run_curves({experiment() / "out"});
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_TRUE(differing_world_keys(runs).empty());
  const auto quartiles = survival_quartiles(runs);
  ASSERT_EQ(quartiles.size(), 2u);
  EXPECT_EQ(quartiles[0].first, "survival");
  ASSERT_EQ(quartiles[0].second.size(), 3u);
  for (const auto& [condition, rows] : quartiles)
    for (const auto& r : rows) {
      EXPECT_EQ(r.runs, 3u);
      EXPECT_LE(r.q1, r.median);
      EXPECT_LE(r.median, r.q3);
    }
  int used = -2;
  const auto tests = pairwise_tests(runs, -1, used);
  EXPECT_EQ(used, 2);
  ASSERT_EQ(tests.size(), 1u);
  EXPECT_TRUE(tests[0].t_valid);
  EXPECT_GE(tests[0].u_p_holm, tests[0].u_p);
  EXPECT_GE(tests[0].a12, 0.0);
  EXPECT_LE(tests[0].a12, 1.0);
  // The elite makes the best survival never decrease within a run.
  for (const auto& r : runs)
    for (std::size_t g = 1; g < r.best.size(); ++g) EXPECT_GE(r.best[g], r.best[g - 1]);
}

TEST(Compare, CommandPrintsFigureOneAndTableTwo) {
  int status = 0;
  const std::string out = capture(kBenthic + " compare " + (experiment() / "out").string(), status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("Best survival per generation"), std::string::npos) << out;
  EXPECT_NE(out.find("survival (n=3)"), std::string::npos) << out;
  EXPECT_NE(out.find("| survival | nm0 |"), std::string::npos) << out;
  const std::string csv =
      capture(kBenthic + " compare --csv " + (experiment() / "out").string(), status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(csv.find("condition,generation,runs,q1,median,q3"), std::string::npos);
}

TEST(Compare, PlotScriptDrawsOneCurvePerCondition) {
  int status = 0;
  const fs::path prefix = experiment() / "plots" / "tiny";
  const std::string out =
      capture("/usr/bin/python3 " BENTHIC_SOURCE_DIR "/jobs/plot_runs.py --out " + prefix.string() +
                  " " + (experiment() / "out").string(),
              status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("curves: 2 conditions, 6 runs"), std::string::npos) << out;
  for (const char* name : {"survival", "final", "archive"})
    for (const char* ext : {".png", ".svg"}) {
      const fs::path file = prefix.string() + "-" + name + ext;
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 1000u) << file;
    }
}

TEST(Compare, MissingOrForeignInputsGetAClearError) {
  int status = 0;
  std::string out = capture(kBenthic + " compare /nonexistent/dir", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("/nonexistent/dir"), std::string::npos) << out;
  const fs::path foreign = experiment() / "foreign.h5";
  std::ofstream(foreign) << "not an HDF5 file";
  out = capture(kBenthic + " compare " + foreign.string(), status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("foreign.h5"), std::string::npos) << out;
}

TEST(Compare, RunsOfDifferentWorldsAreRefusedUnlessForced) {
  int status = 0;
  const fs::path other = experiment() / "other";
  const std::string made =
      capture(kBenthic + " run " + (experiment() / "tiny.toml").string() +
                  " --set world.duration=12 --set experiment.runs_per_condition=1"
                  " --out " +
                  other.string(),
              status);
  ASSERT_EQ(status, 0) << made;
  const std::string both = (experiment() / "out").string() + " " + other.string();
  std::string out = capture(kBenthic + " compare " + both, status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("world.duration"), std::string::npos) << out;
  out = capture(kBenthic + " compare --force " + both, status);
  EXPECT_EQ(status, 0) << out;
}

}  // namespace
}  // namespace benthic
