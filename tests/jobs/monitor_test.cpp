// Following a running experiment: DIR/events.jsonl (a line per generation of each run, per start,
// resume, finish), DIR/status.json's figures, the console's --quiet and time stamps, `benthic
// info DIR DIR` (one table) and `benthic watch` (returns at once on an ended experiment), and the
// time-left estimate that learns the cost trend of the generations seen.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "io/job/job_params.hpp"
#include "jobs/monitor/progress_table.hpp"
#include "jobs/monitor/progress_tracker.hpp"
#include "jobs/monitor/time_left.hpp"
#include "tests/jobs/shared_experiment.hpp"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using test::capture;
using test::kBenthic;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kJob = R"(preset = "paper"
[experiment]
name = "watched"
conditions = ["nm0", "survival"]
runs_per_condition = 1
[evolution]
population = 6
generations = 2
[novelty]
k = 3
[world]
duration = 12.0
max_cells = 30
[output]
trajectory_every = 0
)";

struct Ran {
  int status;
  std::string output;
};

Ran benthic(const std::string& arguments) {
  int status = 0;
  std::string output = capture(kBenthic + " " + arguments + " 2>&1", status);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::vector<nlohmann::json> events_of(const fs::path& dir) {
  std::ifstream in(dir / "events.jsonl");
  std::vector<nlohmann::json> events;
  for (std::string line; std::getline(in, line);) events.push_back(nlohmann::json::parse(line));
  return events;
}

std::vector<std::string> names_of(const std::vector<nlohmann::json>& events) {
  std::vector<std::string> names;
  for (const auto& e : events) names.push_back(e["event"]);
  return names;
}

class Monitor : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    work_ = fs::path(BENTHIC_BINARY_DIR) / "tests" /
            (std::string("monitor_") + info->name() + "_" + std::to_string(getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
    std::ofstream(job()) << kJob;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(work_);
  }
  fs::path job() const { return work_ / "job.toml"; }
  fs::path dir(const std::string& name) const { return work_ / name; }
  Ran run_job(const std::string& name, const std::string& more = "") {
    return benthic("run " + job().string() + " --out " + dir(name).string() + " " + more);
  }

  fs::path work_;
};

TEST_F(Monitor, EventsHoldALinePerGenerationAndPerStartResumeAndFinish) {
  ASSERT_EQ(run_job("a").status, 0);
  std::vector<nlohmann::json> events = events_of(dir("a"));
  EXPECT_EQ(names_of(events),
            (std::vector<std::string>{"start", "generation", "generation", "generation",
                                      "run_finished", "generation", "run_finished", "finish"}))
      << "the runs interleave: nm0-1, survival-1, nm0-1 finishes, survival-1 finishes";
  const std::regex stamp(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)");
  for (const auto& e : events) EXPECT_TRUE(std::regex_match(e["time"].get<std::string>(), stamp));
  const nlohmann::json& g = events[1];
  for (const char* key :
       {"run", "generation", "best", "q1", "median", "q3", "archive_size", "evaluations", "reused",
        "failures", "evaluation_seconds", "wall_seconds"})
    EXPECT_TRUE(g.contains(key)) << key;
  EXPECT_EQ(g["run"], "nm0-1");
  EXPECT_EQ(g["generation"], 0);
  EXPECT_EQ(g["evaluations"], 6);
  EXPECT_EQ(events[0]["experiment"], "watched");

  const Ran resumed = benthic("resume " + dir("a").string() + " --set evolution.generations=3");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  events = events_of(dir("a"));
  ASSERT_EQ(events.size(), 8u + 6u);
  EXPECT_EQ(events[8]["event"], "resume");
  EXPECT_EQ(events[8]["runs_to_continue"], 2);
  EXPECT_EQ(events[9]["event"], "generation");
  EXPECT_EQ(events[9]["generation"], 2);
  EXPECT_EQ(events.back()["event"], "finish");
}

TEST_F(Monitor, StatusJsonHoldsEveryRunsFiguresAndTheOverallOnes) {
  ASSERT_EQ(run_job("a").status, 0);
  std::ifstream in(dir("a") / "status.json");
  const nlohmann::json status = nlohmann::json::parse(in);
  EXPECT_EQ(status["state"], "finished");
  const nlohmann::json& overall = status["overall"];
  EXPECT_EQ(overall["generations_done"], 4);
  EXPECT_EQ(overall["generations_total"], 4);
  EXPECT_GT(overall["evaluations"].get<int>(), 6);
  EXPECT_GT(overall["evaluations_per_second"].get<double>(), 0);
  EXPECT_GT(overall["elapsed_seconds"].get<double>(), 0);
  EXPECT_EQ(overall["seconds_left"], 0.0);
  ASSERT_EQ(status["runs"].size(), 2u);
  for (const nlohmann::json& run : status["runs"]) {
    for (const char* key : {"name", "condition", "seed", "status", "generations_done",
                            "best_so_far", "best_generation", "evaluations",
                            "evaluations_per_second", "elapsed_seconds", "seconds_left"})
      EXPECT_TRUE(run.contains(key)) << key;
    EXPECT_EQ(run["generations_done"], 2);
    EXPECT_GT(run["best_so_far"].get<double>(), 0);
  }
  // The best so far is the run file's, as `benthic info RUN.h5 --json` reads it.
  const Ran stored = benthic("info " + (dir("a") / "runs/nm0-1.h5").string() + " --json");
  ASSERT_EQ(stored.status, 0) << stored.output;
  EXPECT_EQ(nlohmann::json::parse(stored.output)["best"]["survival"],
            status["runs"][0]["best_so_far"]);
}

TEST_F(Monitor, QuietPrintsOnlyTheOverallLinesEachWithItsTime) {
  const Ran quiet = run_job("a", "--quiet");
  ASSERT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_THAT(quiet.output, Not(HasSubstr(" gen ")));
  EXPECT_THAT(quiet.output, Not(HasSubstr("== run nm0-1 finished")));
  const std::regex overall(
      R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ == 2/2 runs done, 4/4 generations, .* evaluations/s, .* elapsed, about 0 s left)");
  EXPECT_TRUE(std::regex_search(quiet.output, overall)) << quiet.output;
  const Ran lines = run_job("b");
  EXPECT_TRUE(
      std::regex_search(lines.output, std::regex(R"(\d\d:\d\d:\d\dZ run nm0-1 +gen +0  best)")))
      << lines.output;
  const Ran bar = run_job("c", "--progress=bar");
  EXPECT_THAT(bar.output, HasSubstr("\r"));
  EXPECT_THAT(bar.output, HasSubstr("] 100%  2/2 runs"));
  EXPECT_EQ(run_job("d", "--progress=dots").status, 2);
}

TEST_F(Monitor, InfoOfTwoDirectoriesPrintsOneTable) {
  ASSERT_EQ(run_job("a").status, 0);
  ASSERT_EQ(run_job("b").status, 0);
  const Ran info = benthic("info " + dir("a").string() + " " + dir("b").string());
  ASSERT_EQ(info.status, 0) << info.output;
  std::istringstream lines(info.output);
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  // The header, two runs and a line per directory, then the line for both.
  ASSERT_EQ(rows.size(), 1u + 2 * 3 + 1) << info.output;
  EXPECT_THAT(rows[0], HasSubstr("best so far"));
  EXPECT_THAT(rows[1], HasSubstr(dir("a").string()));
  EXPECT_THAT(rows[1], HasSubstr("nm0-1"));
  EXPECT_THAT(rows[1], HasSubstr("finished"));
  EXPECT_THAT(rows[1], HasSubstr("2/2"));
  EXPECT_THAT(rows[4], HasSubstr(dir("b").string()));
  EXPECT_THAT(rows[7], HasSubstr("(2 directories)"));
  EXPECT_THAT(rows[7], HasSubstr("4/4 runs done"));
  // A directory of experiment directories stands for them.
  const Ran all = benthic("info " + work_.string());
  EXPECT_EQ(all.output, info.output);
  const Ran json = benthic("info " + dir("a").string() + " " + dir("b").string() + " --json");
  EXPECT_EQ(nlohmann::json::parse(json.output).size(), 2u);
}

TEST_F(Monitor, WatchOfAFinishedExperimentPrintsTheTableAndExits) {
  ASSERT_EQ(run_job("a").status, 0);
  const auto start = std::chrono::steady_clock::now();
  const Ran watched = benthic("watch " + dir("a").string() + " --interval 600");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
  EXPECT_EQ(watched.status, 0) << watched.output;
  EXPECT_THAT(watched.output, HasSubstr("survival-1"));
  EXPECT_THAT(watched.output, HasSubstr("finished"));
}

TEST_F(Monitor, WatchSaysKilledOfARunningDirectoryNoProcessHolds) {
  ASSERT_EQ(run_job("a").status, 0);
  // What a kill -9 leaves: status.json still says running.
  std::ifstream in(dir("a") / "status.json");
  nlohmann::json status = nlohmann::json::parse(in);
  status["state"] = "running";
  status["runs"][1]["status"] = "running";
  std::ofstream(dir("a") / "status.json") << status.dump(2);
  const Ran watched = benthic("watch " + dir("a").string() + " --interval 600");
  EXPECT_EQ(watched.status, 1);
  EXPECT_THAT(watched.output, HasSubstr("killed"));
  EXPECT_THAT(watched.output, HasSubstr("benthic resume"));
}

TEST(GenerationCostTrend, ExtrapolatesARisingCostAndNeverAFallingOne) {
  GenerationCostTrend rising;
  for (int g = 0; g < 20; ++g) rising.add(g, 1.0 + 0.5 * g);
  // Generations 20..29 cost 11, 11.5, ... 15.5: 132.5 together (the mean so far says 57.5).
  EXPECT_NEAR(rising.predicted(20, 30), 132.5, 1e-9);
  GenerationCostTrend falling;
  for (int g = 0; g < 10; ++g) falling.add(g, 10.0 - g);
  EXPECT_NEAR(falling.predicted(10, 12), 2 * 5.5, 1e-9);  // level at the window's mean
  EXPECT_EQ(GenerationCostTrend().predicted(0, 10), 0.0);
}

TEST(ProgressTracker, TimeLeftFollowsTheGrowingCostOfGenerations) {
  // One run of 100 generations whose evaluations cost g seconds at generation g, all of the
  // wall time: after 10 generations (45 s) the 90 left cost 4905 s, not 90 * 4.5 = 405 s.
  const JobParams job;
  std::vector<benthic::Run> runs;
  runs.emplace_back(RunSpec{0, "survival", 1}, job.evo, job.world, RunState{});
  using Clock = ProgressTracker::Clock;
  const Clock::time_point start{};
  ProgressTracker tracker("t", 100, runs, {}, start);
  double elapsed = 0;
  for (int g = 0; g < 10; ++g) {
    GenerationStats stats;
    stats.generation = g;
    stats.evaluation_seconds = g;
    stats.evaluated = 1;
    elapsed += g;
    tracker.generation_scored(runs[0], stats,
                              start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(elapsed)));
  }
  RunState after;
  after.generation = 10;
  tracker.run_advanced(benthic::Run(RunSpec{0, "survival", 1}, job.evo, job.world, after));
  const auto now =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(elapsed));
  const ExperimentProgress p = tracker.progress("running", now);
  ASSERT_TRUE(p.figures.seconds_left);
  EXPECT_NEAR(*p.figures.seconds_left, 4905.0, 1.0);
  EXPECT_NEAR(p.figures.evaluations_per_second, 10.0 / 45.0, 1e-9);
}

}  // namespace
}  // namespace benthic
