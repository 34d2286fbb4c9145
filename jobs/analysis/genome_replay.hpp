// One stored genome replayed in its run's own world (DESIGN.md, "Store seeds, replay for
// trajectories"): evaluated again exactly as the run's evaluator did, simulated once more with a
// trajectory recorder, and both compared, bit for bit, with what the run file stored. A
// difference is a determinism bug. `benthic replay` (jobs/cli/command_replay.cpp) prints it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "engine/world/descriptors.hpp"
#include "engine/world/simulate.hpp"
#include "evo/evaluator.hpp"
#include "jobs/analysis/stored_genome.hpp"

namespace benthic {

// The index of the first value that differs bit for bit, the shorter length when one is a prefix
// of the other; nullopt when the two are identical.
std::optional<std::size_t> first_difference(const std::vector<double>& a,
                                            const std::vector<double>& b);

// What the replay found, next to what the run file stored.
struct Replay {
  Descriptor descriptor = Descriptor::none;
  Evaluation evaluation;    // evaluate_genome: the very call the run's evaluator made
  SimulationResult traced;  // the same simulation with the trajectory recorder attached
  int frames = 0;
  std::vector<std::string> pictures;  // drawn from the trajectory by `replay --png`, if asked
  std::string movie;                  // made from it by `replay --movie`, if asked

  bool survival_matches(const Evaluation& stored) const;
  bool descriptor_matches(const Evaluation& stored) const;
  bool failure_matches(const Evaluation& stored) const;
  // Recording must not change the simulation (the recorder only reads the world).
  bool trace_agrees() const;
  bool identical(const Evaluation& stored) const;
};

// Replays `chosen`, of the run file `run_file`, writing its trajectory to `out` (OUT.h5, and
// OUT.xmf beside it).
Replay replay_stored_genome(const StoredGenome& chosen, const std::string& run_file,
                            const std::string& out);

}  // namespace benthic
