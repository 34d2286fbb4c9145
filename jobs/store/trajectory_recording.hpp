// A champion's trajectory recorded by simulating its genome again (DESIGN.md, "Store seeds,
// replay for trajectories"): the engine runs here, io/store/trajectory_file.hpp only writes the
// frames it is given.
#pragma once

#include <filesystem>

#include "engine/world/simulate.hpp"
#include "io/store/trajectory_file.hpp"

namespace benthic {

// Simulates `genome` in `world` recording every `interval` steps into `path` and its XDMF.
SimulationResult record_trajectory(const std::filesystem::path& path, const WorldParams& world,
                                   const Genome& genome, int interval, const TrajectoryInfo& info,
                                   const EvaluationBudget& budget = {});

}  // namespace benthic
