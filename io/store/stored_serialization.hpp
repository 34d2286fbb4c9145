// The Boost.Serialization of what the store's readers return, for the child that reads a stored
// file and sends it back (io/store/isolated_read.hpp); the model's types they hold are in
// io/serialization.hpp. A field added to one of these types must be added to its serialize():
// tests/io/serialization_test.cpp compares whole values, with every field set.
#pragma once

#include <cstdint>

#include "io/h5/provenance.hpp"
#include "io/serialization.hpp"
#include "io/store/checkpoint.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/run_file.hpp"
#include "io/store/trajectory_file.hpp"

namespace benthic {

namespace h5 {
template <class Archive>
void serialize(Archive& ar, Provenance& p, unsigned) {
  serialize_fields(ar, p.program_version, p.host);
  serialize_as<Archive, int, std::int32_t>(ar, p.ranks);
  serialize_fields(ar, p.created);
}
}  // namespace h5

template <class Archive>
void serialize(Archive& ar, Checkpoint& c, unsigned) {
  serialize_fields(ar, c.spec, c.state, c.job_json);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, c.descriptor_dimension);
  serialize_fields(ar, c.program_version);
}

template <class Archive>
void serialize(Archive& ar, RunEntry& e, unsigned) {
  serialize_fields(ar, e.spec, e.file);
  serialize_as<Archive, RunStatus, std::int32_t>(ar, e.status);
  serialize_as<Archive, int, std::int32_t>(ar, e.generations_done);
}

template <class Archive>
void serialize(Archive& ar, ExperimentRecord& r, unsigned) {
  serialize_fields(ar, r.name, r.job_json);
  serialize_as<Archive, int, std::int32_t>(ar, r.generations);
  serialize_fields(ar, r.provenance, r.runs);
}

template <class Archive>
void serialize(Archive& ar, TrajectoryInfo& i, unsigned) {
  serialize_fields(ar, i.job_json, i.genome_json, i.run);
  serialize_as<Archive, int, std::int32_t>(ar, i.generation);
  serialize_as<Archive, GenomeId, std::uint64_t>(ar, i.genome);
  serialize_fields(ar, i.survival, i.program_version);
}

template <class Archive>
void serialize(Archive& ar, TrajectoryFrame& f, unsigned) {
  serialize_as<Archive, int, std::int32_t>(ar, f.step);
  serialize_fields(ar, f.clock, f.id, f.parent, f.position, f.radius, f.light, f.nutrient, f.state);
}

template <class Archive>
void serialize(Archive& ar, Trajectory& t, unsigned) {
  serialize_fields(ar, t.info);
  serialize_as<Archive, int, std::int32_t>(ar, t.interval);
  serialize_fields(ar, t.frames);
}

template <class Archive>
void serialize(Archive& ar, RunFileHeader& h, unsigned) {
  serialize_fields(ar, h.spec, h.experiment, h.job_json);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, h.descriptor_dimension);
  serialize_fields(ar, h.provenance);
}

template <class Archive>
void serialize(Archive& ar, StatisticsRow& r, unsigned) {
  serialize_fields(ar, r.stats, r.wall_seconds, r.first_row, r.rows);
}

}  // namespace benthic
