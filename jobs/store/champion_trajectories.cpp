#include "jobs/store/champion_trajectories.hpp"

#include <algorithm>

#include "io/genome/genome_file.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/store/trajectory_recording.hpp"

namespace benthic {

std::optional<TrajectoryTask> champion_trajectory(const std::vector<Individual>& population,
                                                  const RunSpec& spec, int generation,
                                                  const std::filesystem::path& path,
                                                  const JobParams& job, const std::string& job_json,
                                                  const std::string& program_version) {
  if (population.empty()) return std::nullopt;
  const auto best = std::max_element(population.begin(), population.end(),
                                     [](const Individual& a, const Individual& b) {
                                       return a.evaluation.survival < b.evaluation.survival;
                                     });
  TrajectoryTask task;
  // Absolute: a worker may have been started in another directory.
  task.path = std::filesystem::absolute(path).string();
  task.interval = job.output.frame_interval;
  task.genome = best->genome;
  task.info.job_json = job_json;
  task.info.genome_json = genome_to_json(best->genome);
  task.info.run = spec.name();
  task.info.generation = generation;
  task.info.genome = best->id;
  task.info.survival = best->evaluation.survival;
  task.info.program_version = program_version;
  return task;
}

LocalTrajectoryRecorder::LocalTrajectoryRecorder(const JobParams& job,
                                                 const std::atomic<bool>* stop)
    : world_(job.world), budget_(job.guards) {
  budget_.stop = stop;
}

void LocalTrajectoryRecorder::record(TrajectoryTask task) {
  record_trajectory(task.path, world_, task.genome, task.interval, task.info, budget_);
}

ChampionTrajectories::ChampionTrajectories(ExperimentLayout layout, const JobParams& job,
                                           std::string job_json, std::string program_version,
                                           TrajectoryRecorder& recorder)
    : layout_(std::move(layout)),
      job_(job),
      job_json_(std::move(job_json)),
      program_version_(std::move(program_version)),
      recorder_(recorder) {}

void ChampionTrajectories::generation_scored(const Run& run, const GenerationStats& stats) {
  if (!trajectory_due(stats.generation, job_)) return;
  std::optional<TrajectoryTask> task = champion_trajectory(
      run.state().population, run.spec(), run.generation(),
      layout_.trajectory_file(run.spec(), run.generation()), job_, job_json_, program_version_);
  if (task) recorder_.record(std::move(*task));
}

}  // namespace benthic
