// Two farms at once on the halves of one launch (MPI_Comm_split): the farm works on the
// communicator it is handed, never on MPI_COMM_WORLD, so two experiments can share an mpirun
// without a message of one reaching the other. Each half stores its own experiment, and both
// must store exactly what a serial run stores (tests/jobs/mpi_compare_stores.py). Registered in
// tests/CMakeLists.txt to run under `mpirun -np 4` (label `mpi`): ranks 0 and 2 are one farm,
// 1 and 3 the other.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/job/job_file.hpp"
#include "jobs/cli/console_options.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/farm/mpi_evaluator.hpp"
#include "jobs/farm/mpi_session.hpp"
#include "jobs/farm/mpi_worker.hpp"
#include "jobs/mpi_launch.hpp"
#include "jobs/store/evolve_and_store.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {
namespace {

namespace fs = std::filesystem;

// 2 conditions x 1 run, 8 genomes, 3 generations, a trajectory every generation.
JobParams small_job() {
  return parse_job(
             "preset = \"paper\"\n"
             "[experiment]\nname = \"split-farms\"\nconditions = [\"survival\", \"nm0\"]\n"
             "runs_per_condition = 1\n"
             "[evolution]\npopulation = 8\ngenerations = 3\n[novelty]\nk = 3\n"
             "[world]\nduration = 20.0\nmax_cells = 40\n"
             "[output]\ntrajectory_every = 1\n",
             "split farms test job")
      .params;
}

// The job evolved into `directory`, on the farm of `farm` (its rank 0 calling) or serially.
void run_experiment(const fs::path& directory, std::optional<MPI_Comm> farm) {
  const JobParams job = small_job();
  ExperimentStore store = ExperimentStore::create(
      directory, job, h5::current_provenance("test", process_count(farm)), true);
  std::vector<Run> runs;
  for (const RunSpec& spec : expand_runs(job.experiment))
    runs.emplace_back(spec, job.evo, job.world);
  std::ostringstream progress;
  ASSERT_TRUE(evolve_and_store(std::move(runs), job, store, farm, SessionStart::started,
                               ConsoleOptions{}, progress))
      << directory;
}

// A directory every rank agrees on: made by world rank 0, its name broadcast.
fs::path shared_work_directory() {
  std::string name(256, '\0');
  if (rank_in(MPI_COMM_WORLD) == 0) {
    std::string pattern = (fs::temp_directory_path() / "benthic-split-farms-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) std::abort();
    name.replace(0, pattern.size(), pattern);
  }
  MPI_Bcast(name.data(), static_cast<int>(name.size()), MPI_CHAR, 0, MPI_COMM_WORLD);
  return fs::path(name.c_str());
}

// MPI_Barrier spins on its core; this one sleeps between polls, so that the ranks waiting for
// the others leave the cores to those that compute.
void sleeping_barrier(MPI_Comm comm) {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Ibarrier(comm, &request);
  for (int done = 0; MPI_Test(&request, &done, MPI_STATUS_IGNORE), !done;)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

TEST(SplitFarms, TwoFarmsOnTheHalvesOfOneLaunchEachStoreWhatASerialRunStores) {
  const int world_rank = rank_in(MPI_COMM_WORLD);
  ASSERT_EQ(size_of(MPI_COMM_WORLD), 4) << "run under mpirun -np 4";
  const fs::path work = shared_work_directory();
  const int half = world_rank % 2;
  MPI_Comm farm = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, half, world_rank, &farm);
  ASSERT_EQ(size_of(farm), 2);
  if (rank_in(farm) == kMasterRank) {
    run_experiment(work / ("farm-" + std::to_string(half)), farm);
    // The reference while this farm's worker waits (sleeping) and the other farm may still run.
    if (world_rank == 0) run_experiment(work / "serial", std::nullopt);
    shut_down_workers(farm);
  } else {
    run_worker(farm, std::cerr);
  }
  MPI_Comm_free(&farm);
  sleeping_barrier(MPI_COMM_WORLD);  // both farms are done
  if (world_rank == 0) {
    const std::string compare = "/usr/bin/python3 " BENTHIC_SOURCE_DIR
                                "/tests/jobs/mpi_compare_stores.py " +
                                (work / "serial").string() + " " + (work / "farm-0").string() +
                                " " + (work / "farm-1").string();
    EXPECT_EQ(std::system(compare.c_str()), 0) << compare;
    if (!HasFailure()) fs::remove_all(work);
  }
  sleeping_barrier(MPI_COMM_WORLD);
}

}  // namespace
}  // namespace benthic

// Our own main (it replaces gtest_main's): every rank runs the test, each in its role.
int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (!benthic::testing::launched_by_mpi_launcher()) {
    std::cout << "needs mpirun -np 4 (ctest -L mpi)\n";
    return 0;
  }
  const benthic::MpiSession mpi(argc, argv);
  if (benthic::rank_in(MPI_COMM_WORLD) != 0) {  // rank 0 reports for all
    ::testing::TestEventListeners& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
