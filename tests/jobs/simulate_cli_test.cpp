// `benthic simulate`, run as the built executable: its text and JSON agree with a direct
// simulate() of the same genome in the same world, and every bad input is a clear error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "engine/world/simulate.hpp"
#include "io/genome/genome_file.hpp"
#include "io/job/job_file.hpp"
#include "io/store/trajectory_file.hpp"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

std::string sample(const std::string& name) {
  return std::string(BENTHIC_SOURCE_DIR) + "/tests/data/genomes/" + name;
}

std::string shipped_job(const std::string& name) {
  return std::string(BENTHIC_SOURCE_DIR) + "/jobs/" + name;
}

// A file of the test's own, removed at the end.
class TempFile {
 public:
  TempFile(const std::string& suffix, const std::string& text = "")
      : path_(std::filesystem::temp_directory_path() /
              ("benthic_simulate_cli_test_" + std::to_string(getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name() + suffix)) {
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }
  std::string text() const {
    std::ifstream in(path_);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

 private:
  std::filesystem::path path_;
};

// `benthic simulate ARGUMENTS` as a separate process, stdout and stderr apart.
Outcome simulate_binary(const std::string& arguments) {
  const std::string binary = std::string(BENTHIC_BINARY_DIR) + "/jobs/benthic";
  if (!std::filesystem::exists(binary)) {
    ADD_FAILURE() << binary << " is not built (cmake --build ... --target benthic)";
    return {};
  }
  const TempFile err(".err");
  FILE* pipe = popen((binary + " simulate " + arguments + " 2>" + err.path()).c_str(), "r");
  Outcome outcome;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    outcome.out.append(buffer, n);
  const int status = pclose(pipe);
  outcome.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  outcome.err = err.text();
  return outcome;
}

// What the command should have computed: the same genome file in the same resolved world.
struct Direct {
  JobParams job;
  SimulationResult result;
};
Direct direct(const std::string& genome_path, const ResolvedJob& resolved) {
  const JobParams& p = resolved.params;
  const Genome genome = load_genome(genome_path, p.world.grn).genome;
  return {p, simulate(p.world, genome, nullptr, p.guards)};
}

nlohmann::json parsed(const Outcome& outcome) {
  try {
    return nlohmann::json::parse(outcome.out);
  } catch (const nlohmann::json::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << outcome.out;
    return {};
  }
}

void expect_json_matches(const nlohmann::json& j, const SimulationResult& r) {
  EXPECT_EQ(j.at("survival").get<double>(), r.survival);  // JSON doubles read back to the bits
  EXPECT_EQ(j.at("stop").get<std::string>(), enum_name(r.stop));
  EXPECT_EQ(j.at("steps").get<int>(), r.steps);
  EXPECT_EQ(j.at("max_cells").get<int>(), r.max_cells);
  EXPECT_EQ(j.at("failed").get<bool>(), r.failed);
  const auto& d = j.at("descriptors");
  EXPECT_EQ(d.at("nm0").get<std::vector<double>>(),
            std::vector<double>(r.descriptors.nm0.begin(), r.descriptors.nm0.end()));
  EXPECT_EQ(d.at("nm1").get<std::vector<double>>(),
            std::vector<double>(r.descriptors.nm1.begin(), r.descriptors.nm1.end()));
  EXPECT_EQ(d.at("nm2").get<std::vector<double>>(), r.descriptors.nm2);
}

TEST(SimulateCli, TextReportsTheSurvivalOfADirectSimulation) {
  const std::string genome = sample("grower_hundred.json");
  const Direct expected = direct(genome, parse_job("", "test"));
  const Outcome o = simulate_binary(genome);
  ASSERT_EQ(o.status, 0) << o.err;
  std::smatch survival;
  ASSERT_TRUE(
      std::regex_search(o.out, survival, std::regex(R"(survival +([0-9.]+) \(stop: (\S+)\))")))
      << o.out;
  EXPECT_NEAR(std::stod(survival[1]), expected.result.survival, 5e-5);  // printed to 4 decimals
  EXPECT_EQ(survival[2].str(), enum_name(expected.result.stop));
  EXPECT_THAT(o.out, AllOf(HasSubstr("max cells  " + std::to_string(expected.result.max_cells)),
                           HasSubstr("steps      " + std::to_string(expected.result.steps)),
                           HasSubstr("Nm0"), HasSubstr("Nm1"), HasSubstr("Nm2"), HasSubstr("t=100"),
                           HasSubstr("wall time"), HasSubstr("paper preset")));
  EXPECT_EQ(o.err, "");
}

TEST(SimulateCli, JsonHoldsTheWholeResultOfADirectSimulation) {
  const std::string genome = sample("grower_hundred.json");
  const Direct expected = direct(genome, parse_job("", "test"));
  const Outcome o = simulate_binary(genome + " --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = parsed(o);
  expect_json_matches(j, expected.result);
  EXPECT_GE(expected.result.max_cells, 20);  // a real organism, not a single cell
  EXPECT_EQ(j.at("preset"), "paper");
  EXPECT_EQ(j.at("world_seed"), 1000);
  EXPECT_TRUE(j.at("job").is_null());
  EXPECT_EQ(j.at("descriptors").at("nm2").size(), 5u * 20 * 20);
  EXPECT_GT(j.at("wall_seconds").get<double>(), 0.0);
}

TEST(SimulateCli, RecordWritesTheTrajectoryOfTheSameEvaluation) {
  const std::string genome = sample("grower_hundred.json");
  const Direct expected = direct(genome, parse_job("", "test", {"output.frame_interval=100"}));
  const TempFile h5(".h5");
  const Outcome o =
      simulate_binary(genome + " --json --set output.frame_interval=100 --record " + h5.path());
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = parsed(o);
  expect_json_matches(j, expected.result);  // recording does not change the evaluation
  EXPECT_EQ(j.at("trajectory").at("xdmf").get<std::string>(), xdmf_path(h5.path()).string());
  const Trajectory t = read_trajectory(h5.path());
  EXPECT_EQ(t.interval, 100);
  ASSERT_FALSE(t.frames.empty());
  // A frame every 100 steps from step 0, and the last step's.
  for (std::size_t f = 0; f + 1 < t.frames.size(); ++f)
    EXPECT_EQ(t.frames[f].step, static_cast<int>(100 * f));
  EXPECT_EQ(t.frames.back().step, expected.result.steps);
  EXPECT_EQ(t.frames.size(), static_cast<std::size_t>((expected.result.steps + 99) / 100 + 1));
  std::size_t largest = 0;
  for (const TrajectoryFrame& frame : t.frames) largest = std::max(largest, frame.radius.size());
  EXPECT_LE(largest, static_cast<std::size_t>(expected.result.max_cells));
  EXPECT_GT(largest, 1u);
  EXPECT_TRUE(std::filesystem::exists(xdmf_path(h5.path())));
  std::filesystem::remove(xdmf_path(h5.path()));

  const Outcome text = simulate_binary(genome + " --record " + h5.path());
  EXPECT_THAT(text.out, HasSubstr("trajectory  " + h5.path()));
  std::filesystem::remove(xdmf_path(h5.path()));
}

TEST(SimulateCli, NoiseSeedsPrintTheDistributionOverDraws) {
  // A 2016 genome that divides: each noise seed is one evaluation with world.noise_seed = seed.
  const std::string genome =
      std::string(BENTHIC_SOURCE_DIR) + "/tests/data/reference-2016/four_cells.dna";
  const Outcome o = simulate_binary(genome + " --preset original-2016 --noise-seeds 1-3,7 --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = parsed(o);
  ASSERT_EQ(j.at("draws").size(), 4u);
  EXPECT_EQ(j.at("noise_keying"), "birth_position");
  std::vector<double> survival;
  const std::vector<int> seeds{1, 2, 3, 7};
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const auto& draw = j.at("draws")[i];
    EXPECT_EQ(draw.at("noise_seed").get<int>(), seeds[i]);
    const Direct expected =
        direct(genome,
               parse_job("", "test",
                         {"preset=original-2016", "world.noise_seed=" + std::to_string(seeds[i])}));
    EXPECT_EQ(draw.at("survival").get<double>(), expected.result.survival);
    EXPECT_EQ(draw.at("max_cells").get<int>(), expected.result.max_cells);
    survival.push_back(expected.result.survival);
  }
  std::sort(survival.begin(), survival.end());
  EXPECT_EQ(j.at("survival").at("median").get<double>(), 0.5 * (survival[1] + survival[2]));
  EXPECT_EQ(j.at("survival").at("min").get<double>(), survival.front());
  const Outcome text = simulate_binary(genome + " --preset original-2016 --noise-seeds 1-3");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_THAT(text.out, AllOf(HasSubstr("noise seed"), HasSubstr("survival over 3 draws: median"),
                              HasSubstr("max cells over 3 draws")));
}

TEST(SimulateCli, BadNoiseSeedsAreAClearError) {
  const std::string genome = sample("small_paper.json");
  for (const char* list : {"5-2", "x", "1,,2", "-3", "99999999999"}) {
    const Outcome o = simulate_binary(genome + " --noise-seeds=" + list);
    EXPECT_EQ(o.status, 1) << list;
    EXPECT_THAT(o.err, HasSubstr(list)) << list;
  }
  const TempFile out(".h5");
  const Outcome o = simulate_binary(genome + " --noise-seeds 1-2 --record " + out.path());
  EXPECT_EQ(o.status, 1);
  EXPECT_THAT(o.err, HasSubstr("--record"));
}

TEST(SimulateCli, JobFileAndOverridesChooseTheWorld) {
  const std::string genome = sample("grower_thousand.json");
  const std::vector<std::string> overrides{"world.seed=7", "world.max_cells=60"};
  const Direct expected = direct(genome, load_job(shipped_job("paper.toml"), overrides));
  const Outcome o = simulate_binary(genome + " --job " + shipped_job("paper.toml") +
                                    " --set world.seed=7 --set world.max_cells=60 --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = parsed(o);
  expect_json_matches(j, expected.result);
  EXPECT_EQ(j.at("world_seed"), 7);
  EXPECT_EQ(j.at("stop"), "too-many-cells");
  EXPECT_GT(j.at("max_cells").get<int>(), 60);
}

TEST(SimulateCli, PresetChoosesTheDefaults) {
  const std::string genome = sample("original_2016_regul.json");
  const Direct expected = direct(genome, parse_job("preset = \"original-2016\"", "test"));
  const Outcome o = simulate_binary(genome + " --preset original-2016 --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = parsed(o);
  expect_json_matches(j, expected.result);
  EXPECT_EQ(j.at("preset"), "original-2016");
  EXPECT_EQ(j.at("descriptors").at("image_size"), expected.job.world.descriptors.image_size);
  EXPECT_TRUE(j.at("warnings").empty());
  EXPECT_EQ(o.err, "");
}

TEST(SimulateCli, ImportWarningsGoToStderr) {
  // A 2016 genome has a bias input that the paper world drops.
  const Outcome o = simulate_binary(sample("original_2016_regul.json") + " --json");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_THAT(o.err, AllOf(HasSubstr("warning"), HasSubstr("bias")));
  const nlohmann::json j = parsed(o);  // stdout stays pure JSON
  EXPECT_EQ(j.at("warnings").size(), 1u);
}

TEST(SimulateCli, OverBudgetIsReportedAsAFailedEvaluation) {
  const Outcome o =
      simulate_binary(sample("grower_hundred.json") + " --set guards.max_steps=100 --json");
  ASSERT_EQ(o.status, 0) << o.err;
  const nlohmann::json j = parsed(o);
  EXPECT_EQ(j.at("stop"), "step-budget");
  EXPECT_EQ(j.at("failed"), true);
  EXPECT_EQ(j.at("steps"), 100);
  EXPECT_THAT(j.at("failure").get<std::string>(), HasSubstr("100"));

  const Outcome text =
      simulate_binary(sample("grower_hundred.json") + " --set guards.max_steps=100");
  EXPECT_THAT(text.out, HasSubstr("failed     step budget"));
}

TEST(SimulateCli, MissingGenomeIsAClearError) {
  const Outcome o = simulate_binary("/nonexistent/genome.json");
  EXPECT_EQ(o.status, 1);
  EXPECT_THAT(o.err, AllOf(HasSubstr("/nonexistent/genome.json"), HasSubstr("cannot be opened")));
  EXPECT_EQ(o.out, "");
}

TEST(SimulateCli, InvalidGenomeIsAClearError) {
  const TempFile broken(".json", "{\"format\": \"benthic-genome\", \"version\": 1,");
  const Outcome o = simulate_binary(broken.path());
  EXPECT_EQ(o.status, 1);
  EXPECT_THAT(o.err, AllOf(HasSubstr(broken.path()), HasSubstr("not valid JSON")));

  const TempFile incomplete(".json", R"({"format": "benthic-genome", "version": 1})");
  const Outcome missing = simulate_binary(incomplete.path());
  EXPECT_EQ(missing.status, 1);
  EXPECT_THAT(missing.err, HasSubstr(incomplete.path()));
}

TEST(SimulateCli, MissingOrInvalidJobIsAClearError) {
  const std::string genome = sample("small_paper.json");
  const Outcome missing = simulate_binary(genome + " --job /nonexistent/job.toml");
  EXPECT_EQ(missing.status, 1);
  EXPECT_THAT(missing.err, AllOf(HasSubstr("/nonexistent/job.toml"), HasSubstr("cannot read")));

  const TempFile job(".toml", "[world]\ndt = -1\n[nutrent]\n");
  const Outcome invalid = simulate_binary(genome + " --job " + job.path());
  EXPECT_EQ(invalid.status, 1);
  EXPECT_THAT(invalid.err, AllOf(HasSubstr("world.dt"), HasSubstr("nutrient")));  // all at once

  const Outcome key = simulate_binary(genome + " --set world.sed=3");
  EXPECT_EQ(key.status, 1);
  EXPECT_THAT(key.err, HasSubstr("world.seed"));  // the suggestion

  const Outcome preset = simulate_binary(genome + " --preset papr");
  EXPECT_EQ(preset.status, 1);
  EXPECT_THAT(preset.err, AllOf(HasSubstr("papr"), HasSubstr("original-2016")));
}

TEST(SimulateCli, MissingGenomeArgumentIsAUsageError) {
  const Outcome o = simulate_binary("");
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, HasSubstr("GENOME"));
}

TEST(SimulateCli, HelpExplainsEveryOption) {
  const Outcome o = simulate_binary("--help");
  EXPECT_EQ(o.status, 0);
  EXPECT_THAT(o.out, AllOf(HasSubstr("GENOME"), HasSubstr("--job"), HasSubstr("--preset"),
                           HasSubstr("--set"), HasSubstr("--json"), HasSubstr("survival"),
                           HasSubstr("stderr"), HasSubstr("Examples")));
}

}  // namespace
}  // namespace benthic
