// The trajectories of champions (output.trajectory_every): when a scored generation is due, the
// first of its best survivals is simulated again and its frames written to
// DIR/trajectories/<run>/gen-NNNNN.h5 (+ .xmf). Who simulates is a TrajectoryRecorder: this
// process (no farm: nobody waits for it), or a worker of the farm, so that the master never
// simulates while the workers wait (jobs/farm/mpi_trajectories.hpp). Resume records again any that
// were due and are missing (ExperimentStore::resume).
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "evo/evaluator.hpp"
#include "evo/experiment_driver.hpp"
#include "io/job/job_params.hpp"
#include "io/store/trajectory_file.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {

// The champion of a scored `population` of run `spec` at `generation` as a trajectory task into
// `path`; nullopt for an empty population. The first of the best survivals: the same individual
// whatever the evaluation order.
std::optional<TrajectoryTask> champion_trajectory(const std::vector<Individual>& population,
                                                  const RunSpec& spec, int generation,
                                                  const std::filesystem::path& path,
                                                  const JobParams& job, const std::string& job_json,
                                                  const std::string& program_version);

// Where trajectory tasks are simulated and written.
class TrajectoryRecorder {
 public:
  virtual ~TrajectoryRecorder() = default;
  virtual void record(TrajectoryTask task) = 0;
  // Returns once every trajectory handed over is written.
  virtual void finish() = 0;
};

// In this process, at once, within the job's [guards]. `stop` (the stop signal's flag during a
// run; nullptr: none) ends a recording at its next step with SimulationInterrupted.
class LocalTrajectoryRecorder final : public TrajectoryRecorder {
 public:
  LocalTrajectoryRecorder(const JobParams& job, const std::atomic<bool>* stop);
  void record(TrajectoryTask task) override;
  void finish() override {}

 private:
  WorldParams world_;
  EvaluationBudget budget_;
};

// Observes the driver: hands every due champion to the recorder.
class ChampionTrajectories final : public ExperimentObserver {
 public:
  ChampionTrajectories(ExperimentLayout layout, const JobParams& job, std::string job_json,
                       std::string program_version, TrajectoryRecorder& recorder);
  void generation_scored(const Run& run, const GenerationStats& stats) override;
  void run_advanced(const Run&) override {}

 private:
  ExperimentLayout layout_;
  JobParams job_;
  std::string job_json_;
  std::string program_version_;
  TrajectoryRecorder& recorder_;
};

}  // namespace benthic
