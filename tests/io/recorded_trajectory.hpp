// The tests of io/ and paraview/ link no jobs/: they record a trajectory with the writer and
// the engine themselves, as jobs/store/trajectory_recording.cpp does.
#pragma once

#include <filesystem>

#include "engine/world/simulate.hpp"
#include "io/store/trajectory_file.hpp"

namespace benthic::test {

inline SimulationResult record_trajectory(const std::filesystem::path& path,
                                          const WorldParams& world, const Genome& genome,
                                          int interval, const TrajectoryInfo& info) {
  TrajectoryWriter writer(path, interval, info);
  const SimulationResult result = simulate(world, genome, &writer);
  writer.finish();
  return result;
}

}  // namespace benthic::test
