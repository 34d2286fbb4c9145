// `benthic plan`: the evaluations it predicts for a job against the simulations a real run of
// that job made, the measured time model read from its run files, and the command's output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "evo/condition.hpp"
#include "io/job/job_file.hpp"
#include "io/store/run_file.hpp"
#include "io/store_testing.hpp"
#include "jobs/plan/cost_model.hpp"
#include "jobs/plan/farm_model.hpp"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kBenthic = BENTHIC_BINARY_DIR "/jobs/benthic";
constexpr const char* kJob =
    "preset = \"paper\"\n[experiment]\nname = \"plan\"\nconditions = [\"survival\", \"nm0\"]\n"
    "runs_per_condition = 2\n[evolution]\npopulation = 24\ngenerations = 4\n[novelty]\nk = 4\n"
    "[world]\nduration = 12.0\nmax_cells = 30\n[output]\ntrajectory_every = 0\n";

std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((command + " 2>&1").c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

// A small experiment made once by the built program.
const fs::path& experiment() {
  static const test::TempDirectory dir("plan_experiment");
  [[maybe_unused]] static const bool made = [](const fs::path& d) {
    std::ofstream(d / "plan.toml") << kJob;
    run(kBenthic + " run " + (d / "plan.toml").string() + " --out " + (d / "out").string());
    return true;
  }(dir.path());
  return dir.path();
}

TEST(Plan, PredictedEvaluationsMatchWhatARunSimulated) {
  const JobParams job = load_job((experiment() / "plan.toml").string()).params;
  double simulated = 0, predicted = 0;
  for (const auto& entry : fs::directory_iterator(experiment() / "out" / "runs")) {
    if (entry.path().extension() != ".h5") continue;
    const RunFile file = RunFile::open(entry.path(), h5::Access::read_only);
    for (int g = 0; g < file.generations_done(); ++g) {
      for (const Individual& ind : file.generation(g)) simulated += ind.needs_evaluation ? 1 : 0;
      predicted += evaluations_in_generation(job, file.header().spec.condition, g);
    }
  }
  ASSERT_GT(simulated, 0);
  // Copies of identical parents (a crossover of a genome with itself) make the real count a little
  // lower than the expectation.
  EXPECT_NEAR(predicted / simulated, 1.0, 0.15) << predicted << " predicted, " << simulated;
  EXPECT_DOUBLE_EQ(evaluations_in_generation(job, "survival", 0), 24.0);
  // 1 - (1 - 0.3)(1 - 0.75) of the 23 non-elite children.
  EXPECT_DOUBLE_EQ(evaluations_in_generation(job, "survival", 1), 23.0 * 0.825);
}

TEST(Plan, MeasuredModelReadsEveryGenerationOfThePilot) {
  const EvaluationTimeModel m = measured_time_model(experiment() / "out");
  ASSERT_EQ(m.mean_seconds.size(), 4u);
  for (double s : m.mean_seconds) EXPECT_GT(s, 0.0);
  EXPECT_GT(m.bytes_per_row, 0.0);
  EXPECT_EQ(m.at(10),
            (m.mean_seconds[0] + m.mean_seconds[1] + m.mean_seconds[2] + m.mean_seconds[3]) /
                4.0);  // past the pilot: its last (up to 5) mean
  EXPECT_THROW(measured_time_model(experiment()), std::exception);  // no runs/ there
}

TEST(Plan, ArchiveGrowthIsThePilotsOrAtMostThePopulation) {
  const JobParams job = load_job((experiment() / "plan.toml").string()).params;
  const EvaluationTimeModel pilot = measured_time_model(experiment() / "out");
  double entries = 0, generations = 0;
  for (const char* run : {"nm0-1.h5", "nm0-2.h5"}) {
    const RunFile file = RunFile::open(experiment() / "out" / "runs" / run, h5::Access::read_only);
    entries += static_cast<double>(file.statistics().back().stats.archive_size);
    generations += file.generations_done();
  }
  ASSERT_GT(entries, 0);
  EXPECT_DOUBLE_EQ(archive_growth(job, pilot, "nm0"), entries / generations);
  EXPECT_DOUBLE_EQ(archive_growth(job, pilot, "survival"), 0.0);
  EXPECT_DOUBLE_EQ(archive_growth(job, default_time_model(job), "nm0"), 24.0);
}

TEST(Plan, TheMastersMemoryHoldsEveryArchiveAndACheckpointsCopyOfTheLargest) {
  JobParams job = load_job((experiment() / "plan.toml").string()).params;
  job.experiment.conditions = {"nm2"};
  job.experiment.runs_per_condition = 3;
  const EvaluationTimeModel model = default_time_model(job);
  const CostPlan three = plan_job(job, 2, model);
  job.experiment.runs_per_condition = 6;
  const CostPlan six = plan_job(job, 2, model);
  const double dimension =
      static_cast<double>(stored_descriptor_dimension("nm2", job.world.descriptors));
  // Each nm2 run archives at most its population every generation: 24 x 4 entries of 8 bytes
  // a value; three runs more add three archives.
  const double archive = 8.0 * dimension * 24 * 4;
  EXPECT_GT(six.master_memory_bytes - three.master_memory_bytes, 3 * archive);
  EXPECT_LT(six.master_memory_bytes - three.master_memory_bytes, 3 * archive + 3 * 2e6);
  EXPECT_GT(three.master_memory_bytes, 30e6 + 4 * archive);  // three, and the checkpoint's copy
}

TEST(Plan, WallTimeFallsWithWorkersAndTheCommandPrintsThePlan) {
  const JobParams job = load_job((experiment() / "plan.toml").string()).params;
  const EvaluationTimeModel m = default_time_model(job);
  const CostPlan one = plan_job(job, 1, m), many = plan_job(job, 8, m);
  EXPECT_DOUBLE_EQ(one.cpu_seconds, many.cpu_seconds);
  EXPECT_LT(many.wall_seconds, one.wall_seconds);
  EXPECT_GT(one.efficiency, many.efficiency);

  const std::string text = run(kBenthic + " plan " + (experiment() / "plan.toml").string() +
                               " --workers 8 --from " + (experiment() / "out").string());
  EXPECT_THAT(text, HasSubstr("evaluations"));
  EXPECT_THAT(text, HasSubstr("on 8 workers"));
  EXPECT_THAT(text, HasSubstr("sbatch --ntasks=9 --time="));
  const nlohmann::json j = nlohmann::json::parse(
      run(kBenthic + " plan " + (experiment() / "plan.toml").string() + " --json"));
  EXPECT_EQ(j.at("runs"), 4);
  EXPECT_GT(j.at("evaluations").get<double>(), 0.0);
  EXPECT_THAT(run(kBenthic + " plan " + (experiment() / "plan.toml").string() + " --workers 0"),
              HasSubstr("--workers"));
}

// SLURM pools --mem-per-cpu over a node's tasks: rank 0's node of k tasks must hold the master
// and k - 1 workers, with half again as margin.
TEST(Plan, TheSbatchMemoryPerCpuLetsRankZerosNodeHoldTheMaster) {
  const std::string plan = kBenthic + " plan " + (experiment() / "plan.toml").string() +
                           " --set 'experiment.conditions=[\"nm2\"]'" +
                           " --set evolution.generations=100 --workers 40";
  const nlohmann::json j = nlohmann::json::parse(run(plan + " --tasks-per-node 8 --json"));
  const double master = j.at("master_memory_bytes"), worker = j.at("worker_memory_bytes");
  ASSERT_GT(master, worker);
  const long per_cpu = std::lround(std::ceil(1.5 * (worker + (master - worker) / 8) / 1048576.0));
  const std::string sbatch = j.at("sbatch");
  EXPECT_THAT(sbatch, HasSubstr("--ntasks=41 "));
  EXPECT_THAT(sbatch, HasSubstr("--mem-per-cpu=" + std::to_string(per_cpu) + "M"));
  EXPECT_THAT(sbatch, HasSubstr("--ntasks-per-node=8"));
  EXPECT_LE(8 * 1.5 * worker + 1.5 * (master - worker), 8.0 * per_cpu * 1048576.0);
  // All on one node: no --ntasks-per-node, the excess shared by every task.
  const nlohmann::json one = nlohmann::json::parse(run(plan + " --tasks-per-node 64 --json"));
  EXPECT_THAT(one.at("sbatch").get<std::string>(), Not(HasSubstr("--ntasks-per-node")));
}

// One run, one generation of 24 genomes of exactly 1 s each: with 24 workers or more every task
// runs at once and the wall time is one evaluation plus the master's handling of the results.
TEST(FarmModel, AGenerationOnEnoughWorkersTakesOneEvaluationAndTheMastersShare) {
  JobParams job = load_job((experiment() / "plan.toml").string()).params;
  job.experiment.conditions = {"survival"};
  job.experiment.runs_per_condition = 1;
  job.evo.evolution.generations = 1;
  EvaluationTimeModel times;
  times.mean_seconds = {1.0};
  times.samples = {{1.0}};
  MasterCosts costs;
  costs.per_result = 0.001, costs.per_generation = 0.5;
  const FarmPrediction wide = simulate_farm(job, times, 64, costs);
  EXPECT_NEAR(wide.wall_seconds, 1.0 + 24 * 0.001 + 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(wide.worker_seconds, 24.0);
  // One worker: the 24 evaluations in a row (the master's handling overlaps the next one).
  const FarmPrediction one = simulate_farm(job, times, 1, costs);
  EXPECT_NEAR(one.wall_seconds, 24.0 + 0.001 + 0.5, 1e-9);
  EXPECT_GT(one.efficiency, 0.97);
}

TEST(FarmModel, AnExpensiveMasterBecomesTheBottleneck) {
  const JobParams job = load_job((experiment() / "plan.toml").string()).params;
  EvaluationTimeModel times;
  times.mean_seconds = {0.01};
  MasterCosts cheap, costly;
  costly.per_result = 0.01;  // as long as an evaluation
  const FarmPrediction fast = simulate_farm(job, times, 16, cheap);
  const FarmPrediction slow = simulate_farm(job, times, 16, costly);
  EXPECT_GT(slow.master_utilisation, 0.9);
  EXPECT_LT(slow.efficiency, 0.2);
  EXPECT_GT(fast.efficiency, slow.efficiency);
  // Deterministic for a seed.
  EXPECT_EQ(simulate_farm(job, times, 16, cheap, 7).wall_seconds,
            simulate_farm(job, times, 16, cheap, 7).wall_seconds);
}

}  // namespace
}  // namespace benthic
