// The messages of the MPI farm (docs/mpi-farm.md): what the master (rank 0) and the workers send
// each other, as bytes. A message's kind travels as its MPI tag; its body is a Boost.Serialization
// binary archive that starts with the message format version and the kind again, so that a body
// read as the wrong kind, or written by another build of the format, is refused with a clear
// error instead of being misread. This file knows nothing of MPI: jobs/ moves the bytes.
//
// Binary archives copy doubles bit for bit (NaN and infinities included), which rank-count
// independence needs; they assume every rank has the same byte order and type sizes, as the
// nodes of one cluster do.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

#include "engine/core/param_info.hpp"
#include "evo/evaluator.hpp"
#include "io/job/job_params.hpp"
#include "io/serialization.hpp"
#include "io/store/trajectory_file.hpp"

namespace benthic {

// The kinds, numbered as their MPI tags.
enum class MessageKind : int {
  job = 1,              // master -> worker: the resolved job (job_to_json); once per farm evaluator
  task = 2,             // master -> worker: one EvaluationTask to evaluate
  result = 3,           // worker -> master: the EvaluationOutcome of the worker's task
  shutdown = 4,         // master -> worker: leave the worker loop (empty body)
  trajectory = 5,       // master -> worker: one TrajectoryTask to simulate and write
  trajectory_done = 6,  // worker -> master: "" when written, or why not
};
inline constexpr EnumNames<MessageKind, 6> enum_names(MessageKind) {
  return {{{"job", MessageKind::job},
           {"task", MessageKind::task},
           {"result", MessageKind::result},
           {"shutdown", MessageKind::shutdown},
           {"trajectory", MessageKind::trajectory},
           {"trajectory_done", MessageKind::trajectory_done}}};
}

// Raised for a body that cannot be decoded: what() names the kind and the problem.
class MessageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Bumped whenever a serialize() below changes.
// 2: a task carries its dimension; trajectory messages.
inline constexpr std::uint32_t kMessageFormatVersion = 2;

std::string encode_job(const JobParams& job);
JobParams decode_job(std::string_view body);
std::string encode_task(const EvaluationTask& task);
EvaluationTask decode_task(std::string_view body);
std::string encode_result(const EvaluationOutcome& outcome);
EvaluationOutcome decode_result(std::string_view body);
std::string encode_trajectory(const TrajectoryTask& task);
TrajectoryTask decode_trajectory(std::string_view body);
// `problem`: "" when the trajectory was written.
std::string encode_trajectory_done(const std::string& problem);
std::string decode_trajectory_done(std::string_view body);
std::string encode_shutdown();
void decode_shutdown(std::string_view body);

// The Boost.Serialization of the farm's own types, found by argument-dependent lookup; those it
// shares with the reading child's results (the genome, an evaluation) are in io/serialization.hpp.

template <class Archive>
void serialize(Archive& ar, EvaluationTask& t, unsigned) {
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, t.run);
  serialize_as<Archive, GenomeId, std::uint64_t>(ar, t.genome_id);
  serialize_fields(ar, t.genome);
  serialize_as<Archive, Descriptor, std::int32_t>(ar, t.descriptor);
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, t.descriptor_dimension);
}

template <class Archive>
void serialize(Archive& ar, TrajectoryTask& t, unsigned) {
  TrajectoryInfo& i = t.info;
  serialize_as<Archive, int, std::int32_t>(ar, t.interval);
  serialize_as<Archive, int, std::int32_t>(ar, i.generation);
  serialize_as<Archive, GenomeId, std::uint64_t>(ar, i.genome);
  serialize_fields(ar, t.path, i.job_json, i.genome_json, i.run, i.survival, i.program_version,
                   t.genome);
}

template <class Archive>
void serialize(Archive& ar, EvaluationOutcome& o, unsigned) {
  serialize_as<Archive, std::size_t, std::uint64_t>(ar, o.run);
  serialize_as<Archive, GenomeId, std::uint64_t>(ar, o.genome_id);
  serialize_fields(ar, o.evaluation);
}

}  // namespace benthic
