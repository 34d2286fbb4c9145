// `benthic export` and `benthic genome` on a small real experiment: every table read back with
// Python's csv module (and JSON lines with json) equals the run files' values bit for bit
// (tests/jobs/export_readback.py, with h5py); the descriptor columns carry the run files' names;
// the grouping keys are columns; a genome written by `benthic genome` re-simulates with
// `benthic simulate` to the stored survival, bit for bit.
#include "jobs/shared_experiment.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace benthic {
namespace {

namespace fs = std::filesystem;

using test::capture;
using test::kBenthic;
const std::string kReadback =
    "/usr/bin/python3 " BENTHIC_SOURCE_DIR "/tests/jobs/export_readback.py";

const fs::path& experiment() {
  static const fs::path dir = test::shared_experiment("export", [](const fs::path& d) {
    test::run_job(d,
                  "preset = \"paper\"\n[experiment]\nname = \"tiny\"\n"
                  "conditions = [\"survival\", \"nm0\", \"nm1\"]\nruns_per_condition = 2\n"
                  "[evolution]\npopulation = 8\ngenerations = 3\n"
                  "[novelty]\nk = 4\n[world]\nduration = 20.0\nmax_cells = 30\n");
  });
  return dir;
}

std::string out_dir() {
  return (experiment() / "out").string();
}

class ExportReadsBack : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(ExportReadsBack, BitForBit) {
  const auto [what, format] = GetParam();
  const fs::path table = experiment() / (std::string(what) + "." + format);
  int status = 0;
  const std::string printed =
      capture(kBenthic + " export " + out_dir() + " --what " + what + " --format " + format +
                  " --out " + table.string() + " 2>&1",
              status);
  ASSERT_EQ(status, 0) << printed;
  const std::string out =
      capture(kReadback + " " + out_dir() + " " + what + " " + table.string() + " 2>&1", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("values identical"), std::string::npos) << out;
}

INSTANTIATE_TEST_SUITE_P(Tables, ExportReadsBack,
                         ::testing::Values(std::pair{"generations", "csv"},
                                           std::pair{"individuals", "csv"},
                                           std::pair{"archive", "csv"}, std::pair{"runs", "csv"},
                                           std::pair{"individuals", "jsonl"},
                                           std::pair{"generations", "jsonl"}));

TEST(Export, OneHeaderWithNamedDescriptorsAndGroupingKeys) {
  int status = 0;
  const std::string csv =
      capture(kBenthic + " export " + out_dir() + " --what individuals", status);
  ASSERT_EQ(status, 0);
  std::istringstream lines(csv);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("experiment,directory,run,condition,seed,generation,", 0), 0u) << header;
  for (const char* name :
       {"nm0_survival", "nm0_max_cells", "nm0_lowest_centre", "nm1_s0_cells", "nm1_s4_min_y"})
    EXPECT_NE(header.find(name), std::string::npos) << name;
  std::string line;
  while (std::getline(lines, line))
    EXPECT_NE(line.rfind("experiment,", 0), 0u) << "a second header";
  // Two experiments that differ in a key: the key is a column.
  const std::string other = (experiment() / "other").string();
  const std::string made =
      capture(kBenthic + " run " + (experiment() / "tiny.toml").string() +
                  " --set evolution.mutation_rate=0.5 --set experiment.runs_per_condition=1"
                  " --set experiment.conditions=[\"nm0\"] --force --out " +
                  other + " 2>&1",
              status);
  ASSERT_EQ(status, 0) << made;
  const std::string both =
      capture(kBenthic + " export " + out_dir() + " " + other + " --keys world.duration", status);
  ASSERT_EQ(status, 0);
  EXPECT_EQ(both.rfind("experiment,directory,run,condition,seed,evolution.mutation_rate,"
                       "world.duration,generation,",
                       0),
            0u)
      << both.substr(0, 200);
  EXPECT_NE(both.find(",0.5,20,"), std::string::npos);
  EXPECT_NE(both.find(",0.75,20,"), std::string::npos);
}

// pandas takes every table as it is (skipped where python3-pandas is missing).
TEST(Export, PandasReadsEveryTableAsItIs) {
  int status = 0;
  capture("/usr/bin/python3 -c 'import pandas' 2>/dev/null", status);
  if (status != 0) GTEST_SKIP() << "python3-pandas is not installed (tools/install-deps.sh)";
  std::string tables;
  for (const char* what : {"runs", "generations", "individuals", "archive"}) {
    const fs::path table = experiment() / (std::string("pandas-") + what + ".csv");
    capture(kBenthic + " export " + out_dir() + " --what " + what + " --out " + table.string() +
                " 2>/dev/null",
            status);
    ASSERT_EQ(status, 0) << what;
    tables += ' ';
    tables += table.string();
  }
  const std::string out = capture(
      "/usr/bin/python3 -c 'import sys, pandas\n"
      "for path in sys.argv[1:]:\n"
      "    d = pandas.read_csv(path)\n"
      "    assert len(d) > 0 and d.seed.dtype.kind == \"i\", path\n"
      "    assert \"generation\" not in d or d.generation.dtype.kind == \"i\", path\n"
      "    assert \"survival\" not in d or d.survival.dtype.kind == \"f\", path\n"
      "    print(path, len(d))' " +
          tables + " 2>&1",
      status);
  EXPECT_EQ(status, 0) << out;
}

TEST(Genome, ExportedGenomeResimulatesToTheStoredSurvival) {
  for (const char* run : {"nm0-1", "nm1-2"}) {
    const std::string file = out_dir() + "/runs/" + run + ".h5";
    const fs::path genome = experiment() / (std::string(run) + ".json");
    const fs::path job = experiment() / (std::string(run) + ".toml");
    int status = 0;
    const std::string printed = capture(kBenthic + " genome " + file + " --job-out " +
                                            job.string() + " > " + genome.string() + " 2>/dev/null",
                                        status);
    ASSERT_EQ(status, 0) << printed;
    const nlohmann::json g = nlohmann::json::parse(std::ifstream(genome));
    EXPECT_EQ(g["format"], "benthic-genome");
    const double stored = g["origin"]["survival"].get<double>();
    const std::string simulated = capture(
        kBenthic + " simulate " + genome.string() + " --job " + job.string() + " --json", status);
    ASSERT_EQ(status, 0) << simulated;
    const nlohmann::json result = nlohmann::json::parse(simulated);
    EXPECT_EQ(result["survival"].get<double>(), stored) << run << ": " << simulated;
  }
  int status = 0;
  // It says what simulate needs to reproduce the run: here the job, whose world.duration (20) is
  // not the preset's.
  const std::string said =
      capture(kBenthic + " genome " + out_dir() + "/runs/nm0-1.h5 --out /dev/null 2>&1", status);
  EXPECT_EQ(status, 0) << said;
  EXPECT_NE(said.find("differs from the preset's defaults (world.duration, world.max_cells)"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("--job JOB.toml` reproduces the stored survival"), std::string::npos) << said;
  const std::string missing = capture(
      kBenthic + " genome " + out_dir() + "/runs/nm0-1.h5 --generation 1 --id 99999 2>&1", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(missing.find("has no genome 99999"), std::string::npos) << missing;
}

}  // namespace
}  // namespace benthic
