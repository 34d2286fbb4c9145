// The MPI farm. The worker's handling of messages is tested in one process; the farm itself needs
// workers, so those tests run only under mpirun (ctest's `mpi` label runs this executable with
// `mpirun -np 3`) and skip themselves otherwise. Under mpirun, rank 0 runs the tests and the
// other ranks serve them as workers, exactly as `benthic` does.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "io/job/job_file.hpp"
#include "io/messages.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/farm/mpi_evaluator.hpp"
#include "jobs/mpi_launch.hpp"
#include "jobs/farm/mpi_session.hpp"
#include "jobs/farm/mpi_worker.hpp"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// 2 conditions x 1 run of 8 genomes, short evaluations: seconds for the whole job.
JobParams small_job(int generations = 2) {
  return parse_job(
             "preset = \"paper\"\n"
             "[experiment]\nconditions = [\"survival\", \"nm2\"]\nruns_per_condition = 1\n"
             "[evolution]\npopulation = 8\ngenerations = " +
                 std::to_string(generations) +
                 "\n[novelty]\nk = 3\n"
                 "[world]\nduration = 20.0\nmax_cells = 40\n",
             "farm test job")
      .params;
}

std::vector<Run> runs_of(const JobParams& job) {
  std::vector<Run> runs;
  for (const RunSpec& spec : expand_runs(job.experiment))
    runs.emplace_back(spec, job.evo, job.world);
  return runs;
}

// The first generation's tasks of every run of the job.
std::vector<EvaluationTask> first_tasks(const JobParams& job) {
  std::vector<EvaluationTask> tasks;
  for (const Run& run : runs_of(job))
    for (EvaluationTask& task : run.pending_tasks()) tasks.push_back(std::move(task));
  return tasks;
}

// What a result says about the genome, the wall-clock time aside.
Evaluation timeless(Evaluation e) {
  e.seconds = 0.0;
  return e;
}

using Results = std::map<std::pair<std::size_t, GenomeId>, Evaluation>;

Results evaluate_all(Evaluator& evaluator, const std::vector<EvaluationTask>& tasks) {
  for (const EvaluationTask& task : tasks) evaluator.submit(task);
  Results results;
  while (evaluator.in_flight() > 0) {
    const std::optional<EvaluationOutcome> outcome = evaluator.next_result();
    if (!outcome) break;
    EXPECT_TRUE(
        results.emplace(std::pair{outcome->run, outcome->genome_id}, timeless(outcome->evaluation))
            .second)
        << "a result came twice";
  }
  return results;
}

Genome not_fitting_the_world(Genome genome) {
  genome.inputs.pop_back();
  return genome;
}

EvaluationOutcome answer(const WorkerJob& worker, const EvaluationTask& task) {
  return decode_result(worker.answer_task(encode_task(task)));
}

// --- the worker, in this process -------------------------------------------------------------

TEST(MpiWorker, AnswersATaskWithWhatEvaluateGenomeGives) {
  const JobParams job = small_job();
  WorkerJob worker(1);
  ASSERT_EQ(worker.accept_job(encode_job(job)), "");
  const EvaluationTask task = first_tasks(job).at(9);  // the nm2 run's second genome
  const EvaluationOutcome outcome = answer(worker, task);
  EXPECT_EQ(outcome.run, task.run);
  EXPECT_EQ(outcome.genome_id, task.genome_id);
  EXPECT_EQ(timeless(outcome.evaluation),
            timeless(evaluate_genome(job.world, task.genome, task.descriptor, job.guards)));
}

TEST(MpiWorker, AnUndecodableTaskIsAFailedResultNamingTheRank) {
  WorkerJob worker(4);
  ASSERT_EQ(worker.accept_job(encode_job(small_job())), "");
  const EvaluationOutcome outcome = decode_result(worker.answer_task("garbage"));
  EXPECT_TRUE(outcome.evaluation.failed);
  EXPECT_EQ(outcome.evaluation.survival, 0.0);
  EXPECT_THAT(outcome.evaluation.failure_reason, StartsWith("rank 4: task message"));
}

TEST(MpiWorker, WithoutAJobEveryTaskFailsSayingSo) {
  const WorkerJob worker(2);
  const EvaluationOutcome outcome = answer(worker, first_tasks(small_job()).front());
  EXPECT_TRUE(outcome.evaluation.failed);
  EXPECT_THAT(outcome.evaluation.failure_reason, HasSubstr("no job received"));
}

TEST(MpiWorker, ARefusedJobIsReportedAndFailsEveryTaskWithItsReason) {
  JobParams invalid = small_job();
  invalid.evo.evolution.population = -1;
  WorkerJob worker(3);
  const std::string problem = worker.accept_job(encode_job(invalid));
  EXPECT_THAT(problem, HasSubstr("evolution.population"));
  const EvaluationOutcome outcome = answer(worker, first_tasks(small_job()).front());
  EXPECT_TRUE(outcome.evaluation.failed);
  EXPECT_THAT(outcome.evaluation.failure_reason,
              AllOf(StartsWith("rank 3: refused the job"), HasSubstr("evolution.population")));
}

TEST(MpiWorker, AGenomeThatDoesNotFitTheWorldIsAFailedResultNotACrash) {
  const JobParams job = small_job();
  WorkerJob worker(1);
  ASSERT_EQ(worker.accept_job(encode_job(job)), "");
  EvaluationTask task = first_tasks(job).front();
  task.genome = not_fitting_the_world(task.genome);
  const EvaluationOutcome outcome = answer(worker, task);
  EXPECT_TRUE(outcome.evaluation.failed);
  EXPECT_FALSE(outcome.evaluation.failure_reason.empty());
  EXPECT_EQ(outcome.evaluation.survival, 0.0);
}

TEST(MpiWorker, WritesAChampionsTrajectoryAndSaysSoOrWhyNot) {
  const JobParams job = small_job();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("benthic-worker-trajectory-" + std::to_string(getpid()));
  TrajectoryTask task;
  task.path = (dir / "gen-00001.h5").string();
  task.interval = 50;
  task.genome = first_tasks(job).front().genome;
  task.info.run = "survival-1";
  task.info.generation = 1;
  WorkerJob without_job(2);
  EXPECT_THAT(decode_trajectory_done(without_job.answer_trajectory(encode_trajectory(task))),
              StartsWith("rank 2: no job received"));
  WorkerJob worker(2);
  ASSERT_EQ(worker.accept_job(encode_job(job)), "");
  EXPECT_EQ(decode_trajectory_done(worker.answer_trajectory(encode_trajectory(task))), "");
  const Trajectory written = read_trajectory(task.path);
  EXPECT_EQ(written.info, task.info);
  EXPECT_FALSE(written.frames.empty());
  EXPECT_TRUE(std::filesystem::exists(xdmf_path(task.path)));
  std::filesystem::remove_all(dir);
}

// --- the farm, under mpirun ------------------------------------------------------------------

class MpiFarm : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mpi_is_active() || size_of(MPI_COMM_WORLD) < 2)
      GTEST_SKIP() << "needs workers: run under mpirun -np 2 or more (ctest -L mpi)";
  }
  static MPI_Comm world() { return MPI_COMM_WORLD; }
};

TEST_F(MpiFarm, TheFactoryChoosesTheFarmAndCountsEveryProcess) {
  const auto evaluator = make_evaluator(small_job(), world(), [] { return false; });
  EXPECT_NE(dynamic_cast<MpiEvaluator*>(evaluator.get()), nullptr);
  EXPECT_EQ(process_count(world()), size_of(world()));
  EXPECT_EQ(process_count(std::nullopt), 1);
}

TEST_F(MpiFarm, GivesTheSerialEvaluatorsResultsBitForBitWhateverTheTasksPerWorker) {
  const JobParams job = small_job();
  const std::vector<EvaluationTask> tasks = first_tasks(job);
  SerialEvaluator serial(job.world, job.guards);
  const Results expected = evaluate_all(serial, tasks);
  for (int tasks_per_worker : {1, 2, 5}) {
    MpiEvaluator farm(
        world(), job, [] { return false; }, tasks_per_worker);
    const Results got = evaluate_all(farm, tasks);
    EXPECT_EQ(got.size(), tasks.size()) << tasks_per_worker;
    EXPECT_EQ(got, expected) << tasks_per_worker;
    EXPECT_EQ(farm.in_flight(), 0u);
    EXPECT_FALSE(farm.next_result().has_value());
  }
}

TEST_F(MpiFarm, ABadGenomeAmongGoodOnesComesBackFailedAndTheOthersAsUsual) {
  const JobParams job = small_job();
  std::vector<EvaluationTask> tasks = first_tasks(job);
  tasks.at(3).genome = not_fitting_the_world(tasks.at(3).genome);
  SerialEvaluator serial(job.world, job.guards);
  MpiEvaluator farm(world(), job, [] { return false; });
  const Results got = evaluate_all(farm, tasks);
  ASSERT_EQ(got.size(), tasks.size());
  EXPECT_EQ(got, evaluate_all(serial, tasks));
  EXPECT_TRUE(got.at({tasks[3].run, tasks[3].genome_id}).failed);
}

// An exception that escapes the evaluation on the worker (here: the worker refuses the job)
// comes back as failed results with the reason and a descriptor novelty can use.
TEST_F(MpiFarm, AnExceptionInTheWorkerIsAFailedResultWithTheRunsDescriptorDimension) {
  JobParams refused = small_job();
  refused.evo.evolution.population = -1;  // the workers' job check refuses it
  const std::vector<EvaluationTask> tasks = first_tasks(small_job());
  MpiEvaluator farm(world(), refused, [] { return false; });
  const Results got = evaluate_all(farm, tasks);
  ASSERT_EQ(got.size(), tasks.size());
  const std::size_t nm2_dimension =
      5 * refused.world.descriptors.image_size * refused.world.descriptors.image_size;
  for (const EvaluationTask& task : tasks) {
    const Evaluation& e = got.at({task.run, task.genome_id});
    EXPECT_TRUE(e.failed);
    EXPECT_THAT(e.failure_reason, AllOf(StartsWith("rank "), HasSubstr("refused")));
    EXPECT_EQ(e.descriptor.size(), task.descriptor == Descriptor::nm2 ? nm2_dimension : 3u);
  }
}

// --- the guards of one evaluation, applied on the workers from the job's [guards] ----------

std::size_t count_failed_with(const Results& results, const std::string& reason) {
  std::size_t n = 0;
  for (const auto& [key, e] : results)
    n += e.failed && e.failure_reason.find(reason) != std::string::npos ? 1 : 0;
  return n;
}

TEST_F(MpiFarm, TheJobsStepBudgetFailsLongerEvaluationsWithTheReasonAsSerialDoes) {
  JobParams job = small_job();
  job.guards.max_steps = 100;  // generation 0's seeds live far longer
  const std::vector<EvaluationTask> tasks = first_tasks(job);
  SerialEvaluator serial(job.world, job.guards);
  MpiEvaluator farm(world(), job, [] { return false; });
  const Results got = evaluate_all(farm, tasks);
  ASSERT_EQ(got.size(), tasks.size());
  EXPECT_EQ(got, evaluate_all(serial, tasks));
  EXPECT_GT(count_failed_with(got, "step budget of 100 steps exceeded"), 0u);
  for (const auto& [key, e] : got) {
    if (e.failed) {
      EXPECT_EQ(e.survival, 0.0);
    }
  }
}

TEST_F(MpiFarm, TheJobsWallClockBudgetFailsLongerEvaluationsAndLeavesTheOthersExact) {
  JobParams job = small_job();
  job.world.simulation.duration = 200.0;  // a quiescent seed lives 41.7 time units: 6255 steps
  const std::vector<EvaluationTask> tasks = first_tasks(job);
  SerialEvaluator unguarded(job.world, job.guards);
  const Results expected = evaluate_all(unguarded, tasks);
  job.guards.wall_seconds = 0.001;  // a budget every long evaluation exceeds
  MpiEvaluator farm(world(), job, [] { return false; });
  const Results got = evaluate_all(farm, tasks);
  ASSERT_EQ(got.size(), tasks.size());
  EXPECT_GT(count_failed_with(got, "wall-clock budget of 0.001"), 0u);
  for (const auto& [key, e] : got) {
    if (e.failed) {
      EXPECT_THAT(e.failure_reason, HasSubstr("wall-clock budget"));
      EXPECT_EQ(e.survival, 0.0);
      EXPECT_EQ(e.descriptor.size(), expected.at(key).descriptor.size());
    } else {
      EXPECT_EQ(e, expected.at(key)) << "genome " << value_of(key.second);
    }
  }
}

TEST_F(MpiFarm, AGenomeWhoseStateTurnsNaNIsAFailedResultNamingTheNumericalError) {
  const JobParams job = small_job();
  std::vector<EvaluationTask> tasks = first_tasks(job);
  EvaluationTask& poisoned = tasks.at(10);  // an nm2 genome: its descriptor's dimension is 5 x D²
  poisoned.genome.beta = std::numeric_limits<double>::quiet_NaN();
  SerialEvaluator serial(job.world, job.guards);
  MpiEvaluator farm(world(), job, [] { return false; });
  const Results got = evaluate_all(farm, tasks);
  ASSERT_EQ(got.size(), tasks.size());
  const Evaluation& e = got.at({poisoned.run, poisoned.genome_id});
  EXPECT_TRUE(e.failed);
  EXPECT_EQ(e.survival, 0.0);
  EXPECT_THAT(e.failure_reason, HasSubstr("numerical error"));
  EXPECT_EQ(e.descriptor.size(), 5u * job.world.descriptors.image_size *
                                     static_cast<std::size_t>(job.world.descriptors.image_size));
  EXPECT_EQ(got, evaluate_all(serial, tasks));
  EXPECT_EQ(count_failed_with(got, ""), 1u);
}

// Corrupts the genome of every fifth genome id on its way to the farm.
class CorruptingEvaluator final : public Evaluator {
 public:
  explicit CorruptingEvaluator(Evaluator& inner) : inner_(inner) {}
  void submit(EvaluationTask task) override {
    if (value_of(task.genome_id) % 5 == 0) task.genome = not_fitting_the_world(task.genome);
    inner_.submit(std::move(task));
  }
  std::optional<EvaluationOutcome> next_result() override { return inner_.next_result(); }
  std::size_t in_flight() const override { return inner_.in_flight(); }

 private:
  Evaluator& inner_;
};

class CountFailures final : public ExperimentObserver {
 public:
  void generation_scored(const Run&, const GenerationStats& stats) override {
    failed += stats.failed;
  }
  void run_advanced(const Run&) override {}
  std::size_t failed = 0;
};

TEST_F(MpiFarm, AJobWithGenomesThatCannotBeSimulatedCompletesWithThemFlaggedFailed) {
  const JobParams job = small_job(3);
  MpiEvaluator farm(world(), job, [] { return false; });
  CorruptingEvaluator corrupting(farm);
  CountFailures failures;
  ExperimentDriver driver(runs_of(job), corrupting, failures);
  ASSERT_TRUE(driver.run());
  EXPECT_GT(failures.failed, 0u);
  for (const benthic::Run& run : driver.runs())
    for (const Individual& individual : run.state().population)
      EXPECT_EQ(individual.evaluation.failed, value_of(individual.result_source) % 5 == 0)
          << run.spec().name() << " genome " << value_of(individual.id);
}

// One bad genome never stops a run: with a step budget most of generation 0 fails, and every run
// still completes its generations with each failure's reason kept.
TEST_F(MpiFarm, ARunWhoseEvaluationsFailTheirBudgetGoesOnToItsLastGeneration) {
  JobParams job = small_job(3);
  job.guards.max_steps = 300;
  MpiEvaluator farm(world(), job, [] { return false; });
  CountFailures failures;
  ExperimentDriver driver(runs_of(job), farm, failures);
  ASSERT_TRUE(driver.run());
  EXPECT_GT(failures.failed, 0u);
  for (const benthic::Run& run : driver.runs()) {
    EXPECT_TRUE(run.finished());
    EXPECT_EQ(run.generation(), 3);
    for (const Individual& individual : run.state().population) {
      if (individual.evaluation.failed) {
        EXPECT_THAT(individual.evaluation.failure_reason, HasSubstr("step budget"));
      }
    }
  }
}

TEST_F(MpiFarm, AStopGivesUpWaitingAndTheWorkersServeTheNextJob) {
  const JobParams job = small_job();
  const std::vector<EvaluationTask> tasks = first_tasks(job);
  {
    bool stop = false;
    MpiEvaluator farm(world(), job, [&] { return stop; });
    for (const EvaluationTask& task : tasks) farm.submit(task);
    ASSERT_TRUE(farm.next_result().has_value());
    stop = true;
    EXPECT_FALSE(farm.next_result().has_value());
    EXPECT_GT(farm.in_flight(), 0u);
  }  // destroyed with tasks in flight: their results are drained
  SerialEvaluator serial(job.world, job.guards);
  MpiEvaluator next(world(), job, [] { return false; });
  EXPECT_EQ(evaluate_all(next, tasks), evaluate_all(serial, tasks));
}

}  // namespace
}  // namespace benthic

// Our own main (it replaces gtest_main's): under mpirun the ranks other than 0 are the workers.
int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!benthic::testing::launched_by_mpi_launcher()) return RUN_ALL_TESTS();
  const benthic::MpiSession mpi(argc, argv);
  if (benthic::rank_in(MPI_COMM_WORLD) != benthic::kMasterRank) {
    benthic::run_worker(MPI_COMM_WORLD, std::cerr);
    return 0;
  }
  const int status = RUN_ALL_TESTS();
  benthic::shut_down_workers(MPI_COMM_WORLD);
  return status;
}
