#include "jobs/store/evolve_and_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/world/descriptors.hpp"
#include "engine/world/simulate.hpp"
#include "evo/breeding.hpp"
#include "io/genome/genome_file.hpp"
#include "io/h5/atomic_file.hpp"
#include "io/job/job_file.hpp"
#include "io/store/checkpoint.hpp"
#include "io/store/model_revision_check.hpp"
#include "io/store/run_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "jobs/cli/console_progress.hpp"
#include "jobs/cli/stop_signal.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/monitor/experiment_monitor.hpp"
#include "jobs/monitor/status_file.hpp"
#include "jobs/store/champion_trajectories.hpp"

namespace benthic {
namespace {

// Fans the driver's events out in order: the store first (so nothing is announced that is not
// stored), then the champions' trajectories, the monitor (events.jsonl, status.json) and the
// console.
class ObserversInOrder final : public ExperimentObserver {
 public:
  explicit ObserversInOrder(std::vector<ExperimentObserver*> observers)
      : observers_(std::move(observers)) {}
  void generation_scored(const Run& run, const GenerationStats& stats) override {
    for (ExperimentObserver* o : observers_) o->generation_scored(run, stats);
  }
  void run_advanced(const Run& run) override {
    for (ExperimentObserver* o : observers_) o->run_advanced(run);
  }

 private:
  std::vector<ExperimentObserver*> observers_;
};

}  // namespace

bool evolve_and_store(std::vector<Run> runs, const JobParams& job, ExperimentStore& store,
                      std::optional<MPI_Comm> farm, SessionStart start,
                      const ConsoleOptions& console, std::ostream& out) {
  // A first signal stops at the next step of the evaluation in this process (the serial
  // evaluator drops it: resume does it again) or at the next result of the farm; a second one
  // ends the process at once, leaving what a kill leaves, which resume continues.
  set_exit_message(
      "benthic: second stop signal: exiting at once; every run is checkpointed: "
      "continue with `benthic resume " +
      store.layout().directory.string() + "`");
  install_stop_signals(SecondSignal::exits_now);
  // The recorder outlives the evaluator: the MpiEvaluator's destructor takes the results the
  // workers are sending (a large one waits for the master) before the recorder waits for the
  // trajectories they hold behind them. It is made second: the evaluator sends the job.
  std::unique_ptr<TrajectoryRecorder> recorder;
  auto evaluator = make_evaluator(job, farm, stop_requested);
  recorder = make_trajectory_recorder(job, farm);
  ChampionTrajectories champions(store.layout(), job, store.record().job_json,
                                 store.program_version(), *recorder);
  ExperimentMonitor monitor(store.layout(), store.record(), runs, start, process_count(farm));
  ConsoleProgress progress(out, runs, console, [&monitor] { return monitor.progress(); });
  ObserversInOrder observers({&store, &champions, &monitor, &progress});
  ExperimentDriver driver(std::move(runs), *evaluator, observers);
  bool finished = false;
  try {
    finished = driver.run(stop_requested);
    if (finished) recorder->finish();  // every trajectory that was due is written
  } catch (const SimulationInterrupted&) {
    // In a best genome's trajectory recorded in this process: that generation has no checkpoint
    // yet, so resume scores it again, as after a kill at that instant.
  } catch (const std::exception& e) {
    progress.close();
    try {
      monitor.failed(e.what());
    } catch (const std::exception&) {
      // The same full disk, most likely: the job's own error is the one to report.
    }
    throw;
  }
  progress.close();
  // After a stop the job is marked stopped first; the recorder's destructor then waits for the
  // trajectories the workers hold (a kill meanwhile: resume records them again).
  store.close();
  monitor.close(finished, stop_signal());
  return finished;
}

}  // namespace benthic
