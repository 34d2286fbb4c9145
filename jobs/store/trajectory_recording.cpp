#include "jobs/store/trajectory_recording.hpp"

namespace benthic {

SimulationResult record_trajectory(const std::filesystem::path& path, const WorldParams& world,
                                   const Genome& genome, int interval, const TrajectoryInfo& info,
                                   const EvaluationBudget& budget) {
  TrajectoryWriter writer(path, interval, info);
  SimulationResult result = simulate(world, genome, &writer, budget);
  writer.finish();
  return result;
}

}  // namespace benthic
