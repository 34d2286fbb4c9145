// `benthic compare` on small real experiments made by the test: grouping by experiment and
// condition, labels, --group-by, refusal of runs that differ in keys not grouped by, pairing by
// seed only where both groups hold the same seeds, no test without degrees of freedom, the
// low-power warning, the CSV tables, the tests against scipy, and the figures.
#include "jobs/analysis/compare.hpp"
#include "jobs/shared_experiment.hpp"

#include <nlohmann/json.hpp>

#include "engine/core/model_revision.hpp"
#include "io/store/run_file.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace benthic {
namespace {

namespace fs = std::filesystem;

// The command's output, its standard error too unless `with_errors` is false.
std::string capture(const std::string& command, int& status, bool with_errors = true) {
  const std::string line = command + (with_errors ? " 2>&1" : " 2>/dev/null");
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(line.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  status = pclose(pipe.release());
  return out;
}

const std::string kBenthic = BENTHIC_BINARY_DIR "/jobs/benthic";

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Small experiments shared by the tests of this file (made once, tests/jobs/shared_experiment.hpp):
//   out      tiny: survival and nm0, seeds 1-3 (mutation rate 0.75, the preset's)
//   mr05     mr05: nm0, seeds 1-3, evolution.mutation_rate 0.5
//   same     tiny again (same name): nm0, seeds 1-2, mutation rate 0.5
//   late     tiny: nm0, seeds 11-12 (mutation rate 0.75)
const fs::path& experiments() {
  static const fs::path dir = test::shared_experiment("compare", [](const fs::path& d) {
    std::ofstream(d / "tiny.toml")
        << "preset = \"paper\"\n[experiment]\nname = \"tiny\"\n"
           "conditions = [\"survival\", \"nm0\"]\nruns_per_condition = 3\n"
           "[evolution]\npopulation = 8\ngenerations = 3\n"
           "[novelty]\nk = 4\n[world]\nduration = 15.0\nmax_cells = 30\n";
    const std::string job = kBenthic + " run " + (d / "tiny.toml").string();
    for (const auto& [out, sets] : std::vector<std::pair<std::string, std::string>>{
             {"out", ""},
             {"mr05",
              " --set experiment.name=mr05 --set evolution.mutation_rate=0.5"
              " --set experiment.conditions=[\"nm0\"]"},
             {"same",
              " --set evolution.mutation_rate=0.5 --set experiment.conditions=[\"nm0\"]"
              " --set experiment.runs_per_condition=2"},
             {"late",
              " --set experiment.conditions=[\"nm0\"] --set experiment.first_seed=11"
              " --set experiment.runs_per_condition=2"}}) {
      int status = 0;
      const std::string printed = capture(job + sets + " --out " + (d / out).string(), status);
      EXPECT_EQ(status, 0) << printed;
    }
  });
  return dir;
}

std::string path(const std::string& name) {
  return (experiments() / name).string();
}

TEST(Compare, OneExperimentIsGroupedByConditionAndPairedBySeed) {
  const Comparison c = load_comparison({experiments() / "out"}, {});
  ASSERT_EQ(c.runs.size(), 6u);
  ASSERT_EQ(c.grouping.groups.size(), 2u);
  EXPECT_EQ(c.grouping.groups[0].label, "survival");
  EXPECT_EQ(c.grouping.groups[1].label, "nm0");
  EXPECT_TRUE(c.grouping.between.empty());
  const auto quartiles = survival_quartiles(c);
  ASSERT_EQ(quartiles.size(), 2u);
  ASSERT_EQ(quartiles[0].second.size(), 3u);
  for (const auto& [label, rows] : quartiles)
    for (const auto& r : rows) {
      EXPECT_EQ(r.runs, 3u);
      EXPECT_LE(r.q1, r.median);
      EXPECT_LE(r.median, r.q3);
    }
  int used = -2;
  const auto tests = pairwise_tests(c, -1, used);
  EXPECT_EQ(used, 2);
  ASSERT_EQ(tests.size(), 1u);
  EXPECT_TRUE(tests[0].paired);
  EXPECT_GE(tests[0].a12, 0.0);
  EXPECT_LE(tests[0].a12, 1.0);
  // Three runs a group: little power, said once.
  ASSERT_EQ(c.grouping.warnings.size(), 1u);
  EXPECT_TRUE(contains(c.grouping.warnings[0], "group 'survival' 3, 'nm0' 3"))
      << c.grouping.warnings[0];
  EXPECT_TRUE(contains(c.grouping.warnings[0], "little power")) << c.grouping.warnings[0];
  // The elite makes the best survival never decrease within a run.
  for (const auto& r : c.curves)
    for (std::size_t g = 1; g < r.best.size(); ++g) EXPECT_GE(r.best[g], r.best[g - 1]);
}

TEST(Compare, CommandPrintsGroupsFigureOneAndTableTwo) {
  int status = 0;
  const std::string out = capture(kBenthic + " compare " + path("out"), status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_TRUE(contains(out, "Best survival per generation")) << out;
  EXPECT_TRUE(contains(out, "survival (n=3)")) << out;
  EXPECT_TRUE(contains(out, "| survival | nm0 |")) << out;
  EXPECT_TRUE(contains(out, "paired by seed")) << out;
  EXPECT_TRUE(contains(out, "Warning: few runs (group 'survival' 3, 'nm0' 3)")) << out;
  // --csv is one table: one header, then rows of the same number of fields.
  const std::string csv = capture(kBenthic + " compare --csv " + path("out"), status, false);
  EXPECT_EQ(status, 0);
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "group,experiment,condition,generation,runs,q1,median,q3");
  int rows = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 7) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 6);
}

TEST(Compare, TwoExperimentsAreTwoGroupsLabelledByTheirNames) {
  int status = 0;
  const std::string out =
      capture(kBenthic + " compare " + path("out") + " " + path("mr05"), status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_TRUE(contains(out, "tiny/nm0 (n=3)")) << out;
  EXPECT_TRUE(contains(out, "mr05/nm0 (n=3)")) << out;
  EXPECT_TRUE(contains(out, "differ in: evolution.mutation_rate")) << out;
  // --label renames an experiment.
  const std::string labelled = capture(kBenthic + " compare " + path("out") + " " + path("mr05") +
                                           " --label " + path("mr05") + "=low",
                                       status);
  ASSERT_EQ(status, 0) << labelled;
  EXPECT_TRUE(contains(labelled, "low/nm0 (n=3)")) << labelled;
  const std::string unknown =
      capture(kBenthic + " compare " + path("out") + " --label /nowhere=x", status);
  EXPECT_NE(status, 0);
  EXPECT_TRUE(contains(unknown, "/nowhere")) << unknown;
}

// "Does mutation rate 0.5 beat 0.75 under nm0?" in one command.
TEST(Compare, WhereKeepsOnlyTheRunsAsked) {
  int status = 0;
  const std::string out = capture(
      kBenthic + " compare " + path("out") + " " + path("mr05") + " --where condition=nm0", status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_TRUE(contains(out, "| tiny | mr05 |")) << out;
  EXPECT_TRUE(contains(out, "| tiny | 3 | 1 2 3 | 0.75 |")) << out;  // the key's value per group
  EXPECT_TRUE(contains(out, "| mr05 | 3 | 1 2 3 | 0.5 |")) << out;
  EXPECT_FALSE(contains(out, "survival (n=")) << out;
  // Numbers compare by value; a value no run has is named with the values there are.
  const std::string by_value = capture(kBenthic + " compare " + path("out") + " " + path("mr05") +
                                           " --where evolution.mutation_rate=0.50",
                                       status);
  EXPECT_EQ(status, 0) << by_value;
  const std::string none =
      capture(kBenthic + " compare " + path("out") + " --where condition=nm3", status);
  EXPECT_NE(status, 0);
  EXPECT_TRUE(contains(none, "condition is nm0, survival")) << none;
}

TEST(Compare, RunsThatDifferInAKeyNotGroupedByAreRefused) {
  int status = 0;
  // Same experiment name, other mutation rate: one group would mix them.
  const std::string both = path("out") + " " + path("same");
  std::string out = capture(kBenthic + " compare " + both, status);
  EXPECT_NE(status, 0);
  EXPECT_TRUE(contains(out, "group 'nm0' mixes runs that differ in evolution.mutation_rate"))
      << out;
  EXPECT_TRUE(contains(out, "--group-by")) << out;
  // Grouped by the key (and the condition), they compare.
  out = capture(kBenthic + " compare " + both + " --group-by evolution.mutation_rate,condition",
                status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_TRUE(contains(out, "mutation_rate=0.5/nm0 (n=2)")) << out;
  EXPECT_TRUE(contains(out, "mutation_rate=0.75/nm0 (n=3)")) << out;
  // Grouped by the key alone, the conditions would be pooled: refused, naming the condition.
  out = capture(kBenthic + " compare " + both + " --group-by evolution.mutation_rate", status);
  EXPECT_NE(status, 0);
  EXPECT_TRUE(contains(out, "differ in condition")) << out;
  // Pooled anyway when asked, with a warning.
  out = capture(kBenthic + " compare " + both + " --allow-differences", status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_TRUE(contains(out, "(allowed)")) << out;
  // An unknown key is named, with the closest one.
  out = capture(kBenthic + " compare " + both + " --group-by evolution.mutation_rat", status);
  EXPECT_NE(status, 0);
  EXPECT_TRUE(contains(out, "did you mean 'evolution.mutation_rate'")) << out;
}

TEST(Compare, GroupsOfOtherSeedsAreTestedUnpairedAndEmptyTestsAreNotPrinted) {
  Comparison c = load_comparison({experiments() / "out", experiments() / "late"},
                                 {{{path("late"), "late"}}, {}, false});
  int used = 0;
  const auto tests = pairwise_tests(c, -1, used);
  ASSERT_EQ(tests.size(), 3u);  // tiny/survival, tiny/nm0, late/nm0
  EXPECT_TRUE(tests[0].paired);
  EXPECT_FALSE(tests[1].paired);  // seeds 1-3 against 11-12: Welch
  EXPECT_FALSE(tests[2].paired);
  int status = 0;
  const std::string out = capture(kBenthic + " compare " + path("out") + " " + path("late") +
                                      " --label " + path("late") + "=late",
                                  status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_TRUE(contains(out, "Welch, unpaired")) << out;
  // One run a group: no degrees of freedom, no t-test printed.
  const std::string single = capture(kBenthic + " compare " + path("out") + "/runs/nm0-1.h5 " +
                                         path("out") + "/runs/survival-1.h5",
                                     status);
  ASSERT_EQ(status, 0) << single;
  EXPECT_TRUE(contains(single, "not tested")) << single;
  EXPECT_FALSE(contains(single, "| inf")) << single;
  EXPECT_FALSE(contains(single, "nan")) << single;
}

// The tests' numbers equal scipy's on the runs' values read with h5py.
TEST(Compare, TestsEqualScipyOnTheStoredValues) {
  int status = 0;
  const std::string csv = capture(kBenthic + " compare --tests-csv " + path("out") + " " +
                                      path("late") + " --label " + path("late") + "=late",
                                  status, false);
  ASSERT_EQ(status, 0) << csv;
  const fs::path file = experiments() / "tests.csv";
  std::ofstream(file) << csv;
  const std::string script = R"PY(
import csv, glob, sys, warnings, h5py
warnings.simplefilter("ignore")
from scipy import stats
def best(pattern):
    out = {}
    for p in glob.glob(pattern):
        with h5py.File(p, "r") as f:
            out[int(f.attrs["seed"])] = f["statistics/best"][2]
    return [out[s] for s in sorted(out)]
d = sys.argv[1]
groups = {"tiny/survival": best(d + "/out/runs/survival-*.h5"),
          "tiny/nm0": best(d + "/out/runs/nm0-*.h5"), "late/nm0": best(d + "/late/runs/nm0-*.h5")}
for row in csv.DictReader(open(d + "/tests.csv")):
    a, b = groups[row["a"]], groups[row["b"]]
    if row["t"]:
        r = stats.ttest_rel(a, b) if row["t_test"] == "paired" else stats.ttest_ind(a, b, equal_var=False)
        assert abs(float(row["t"]) - r.statistic) <= 1e-9 * abs(r.statistic), (row, r)
        assert abs(float(row["t_p"]) - r.pvalue) <= 1e-9, (row, r)
    if row["u"]:
        u = stats.mannwhitneyu(a, b, alternative="two-sided", method="asymptotic")
        assert float(row["u"]) == u.statistic and abs(float(row["u_p"]) - u.pvalue) <= 1e-12, (row, u)
    print("checked", row["a"], row["b"], row["t_test"])
)PY";
  std::ofstream(experiments() / "check.py") << script;
  const std::string out = capture(
      "/usr/bin/python3 " + (experiments() / "check.py").string() + " " + experiments().string(),
      status);
  EXPECT_EQ(status, 0) << out;
  std::size_t checked = 0;
  for (std::size_t at = out.find("checked "); at != std::string::npos;
       at = out.find("checked ", at + 1))
    ++checked;
  EXPECT_EQ(checked, 3u) << out;
}

TEST(Compare, PlotWritesPaperFiguresNamedAfterTheComparison) {
  int status = 0;
  const fs::path dir = experiments() / "figures";
  const std::string out =
      capture(kBenthic + " compare " + path("out") + " --plot " + dir.string(), status);
  ASSERT_EQ(status, 0) << out;
  for (const char* name :
       {"survival", "final", "archive", "descriptors-survival", "descriptors-nm0"})
    for (const char* ext : {".pdf", ".svg", ".png"}) {
      const fs::path file = dir / (std::string("survival-vs-nm0-") + name + ext);
      ASSERT_TRUE(fs::exists(file)) << file << "\n" << out;
      EXPECT_GT(fs::file_size(file), 1000u) << file;
    }
  for (const char* name :
       {"survival-vs-nm0.json", "survival-vs-nm0-quartiles.csv", "survival-vs-nm0-tests.csv"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
}

TEST(Compare, ArchiveFigureIsLeftOutWhenNoGroupHasAnArchive) {
  int status = 0;
  const fs::path dir = experiments() / "figures-survival";
  const std::string out =
      capture(kBenthic + " compare " + path("out") + "/runs/survival-1.h5 " + path("out") +
                  "/runs/survival-2.h5 --plot " + dir.string() + " --name s",
              status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_TRUE(fs::exists(dir / "s-survival.pdf")) << out;
  EXPECT_FALSE(fs::exists(dir / "s-archive.pdf")) << out;
}

TEST(Compare, MissingOrForeignInputsGetAClearError) {
  int status = 0;
  std::string out = capture(kBenthic + " compare /nonexistent/dir", status);
  EXPECT_NE(status, 0);
  EXPECT_TRUE(contains(out, "/nonexistent/dir")) << out;
  const fs::path foreign = experiments() / "foreign.h5";
  std::ofstream(foreign) << "not an HDF5 file";
  out = capture(kBenthic + " compare " + foreign.string(), status);
  EXPECT_NE(status, 0);
  EXPECT_TRUE(contains(out, "foreign.h5")) << out;
}

TEST(Compare, RunsOfDifferentModelRevisionsAreRefusedNamingBoth) {
  // A copy of a run whose stored job has no model_revision: written before revisions (1).
  const fs::path old_dir = experiments() / "revision-1";
  fs::create_directories(old_dir);
  const fs::path old_file = old_dir / "nm0-1.h5";
  fs::copy_file(experiments() / "late" / "runs" / "nm0-11.h5", old_file,
                fs::copy_options::overwrite_existing);
  {
    RunFile file = RunFile::open(old_file, h5::Access::read_write);
    nlohmann::json job = nlohmann::json::parse(file.header().job_json);
    job.erase("model_revision");
    file.replace_job(job.dump());
  }
  int status = 0;
  const std::string out =
      capture(kBenthic + " compare " + path("late") + " " + old_file.string(), status);
  EXPECT_NE(status, 0) << out;
  EXPECT_TRUE(contains(out, "cannot mix results of different model revisions")) << out;
  EXPECT_TRUE(contains(out, "model revision 1")) << out;
  EXPECT_TRUE(contains(out, "model revision " + std::to_string(kModelRevision))) << out;
}

TEST(Compare, ADirectoryOfExperimentsIsReadLikeAnArrayJob) {
  // experiments() holds out/, mr05/, same/, late/: read as one input they mix mutation rates.
  int status = 0;
  const std::string out = capture(kBenthic + " compare " + experiments().string() +
                                      " --group-by experiment,evolution.mutation_rate,condition",
                                  status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_TRUE(contains(out, "(n=5)")) << out;  // tiny, 0.75, nm0: seeds 1-3 and 11-12
}

}  // namespace
}  // namespace benthic
