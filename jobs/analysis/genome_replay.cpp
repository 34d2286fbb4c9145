// One stored genome replayed and compared bit for bit with the run file; see genome_replay.hpp.
#include "jobs/analysis/genome_replay.hpp"

#include <algorithm>
#include <cstdint>

#include "engine/core/same_bits.hpp"
#include "evo/condition.hpp"
#include "io/genome/genome_file.hpp"
#include "io/h5/attribute.hpp"
#include "io/h5/file.hpp"
#include "io/store/trajectory_file.hpp"
#include "jobs/store/trajectory_recording.hpp"

namespace benthic {

std::optional<std::size_t> first_difference(const std::vector<double>& a,
                                            const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i)
    if (!same_bits(a[i], b[i])) return i;
  if (a.size() != b.size()) return n;
  return std::nullopt;
}

bool Replay::survival_matches(const Evaluation& stored) const {
  return same_bits(evaluation.survival, stored.survival);
}

bool Replay::descriptor_matches(const Evaluation& stored) const {
  return !first_difference(evaluation.descriptor, stored.descriptor);
}

bool Replay::failure_matches(const Evaluation& stored) const {
  return evaluation.failed == stored.failed && evaluation.failure_reason == stored.failure_reason;
}

bool Replay::trace_agrees() const {
  return traced.failed == evaluation.failed &&
         (traced.failed || same_bits(traced.survival, evaluation.survival)) &&
         !first_difference(shape_of(descriptor).values(traced.descriptors), evaluation.descriptor);
}

bool Replay::identical(const Evaluation& stored) const {
  return survival_matches(stored) && descriptor_matches(stored) && failure_matches(stored) &&
         trace_agrees();
}

Replay replay_stored_genome(const StoredGenome& chosen, const std::string& run_file,
                            const std::string& out) {
  const JobParams& job = chosen.job;
  const Individual& ind = chosen.individual;
  Replay r;
  r.descriptor = parse_condition(chosen.header.spec.condition, job.evo.novelty).descriptor;
  r.evaluation = evaluate_genome(job.world, ind.genome, r.descriptor, job.guards);

  TrajectoryInfo info;
  info.job_json = chosen.header.job_json;
  info.genome_json = genome_to_json(ind.genome, {{"run_file", run_file},
                                                 {"run", chosen.header.spec.name()},
                                                 {"generation", chosen.generation},
                                                 {"genome_id", value_of(ind.id)}});
  info.run = chosen.header.spec.name();
  info.generation = chosen.generation;
  info.genome = ind.id;
  info.survival = ind.evaluation.survival;
  info.program_version = BENTHIC_VERSION;
  r.traced =
      record_trajectory(out, job.world, ind.genome, job.output.frame_interval, info, job.guards);
  r.frames = h5::read_attribute<std::int32_t>(
      h5::open_schema(out, kTrajectorySchema, kTrajectorySchemaVersion), "frames");
  return r;
}

}  // namespace benthic
