#include "io/messages.hpp"

#include <exception>
#include <sstream>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include "io/job/job_file.hpp"

namespace benthic {
namespace {

// The archive's own header names the Boost version; ours (format version and kind) is enough.
constexpr unsigned kArchiveFlags = boost::archive::no_header;

// A body: the format version, the kind, then whatever `write(archive)` adds.
template <class Write>
std::string encode(MessageKind kind, Write write) {
  std::ostringstream bytes(std::ios::binary);
  {
    boost::archive::binary_oarchive ar(bytes, kArchiveFlags);
    std::uint32_t version = kMessageFormatVersion;
    int tag = static_cast<int>(kind);
    serialize_fields(ar, version, tag);
    write(ar);
  }
  return std::move(bytes).str();
}

// Checks the header of a body of `kind` and lets `read(archive)` take the rest; every failure,
// a truncated or foreign body included, becomes a MessageError naming the kind.
template <class Read>
void decode(MessageKind kind, std::string_view body, Read read) {
  const std::string context = std::string(enum_name(kind)) + " message: ";
  try {
    std::istringstream bytes(std::string(body), std::ios::binary);
    boost::archive::binary_iarchive ar(bytes, kArchiveFlags);
    std::uint32_t version = 0;
    int tag = 0;
    serialize_fields(ar, version, tag);
    if (version != kMessageFormatVersion)
      throw MessageError(context + "format version " + std::to_string(version) + ", expected " +
                         std::to_string(kMessageFormatVersion) +
                         " (every rank must run the same benthic)");
    if (tag != static_cast<int>(kind))
      throw MessageError(context + "the body is of kind " + std::to_string(tag));
    read(ar);
  } catch (const MessageError&) {
    throw;
  } catch (const std::exception& e) {
    throw MessageError(context + "cannot be decoded (" + e.what() + ")");
  }
}

}  // namespace

std::string encode_job(const JobParams& job) {
  return encode(MessageKind::job, [&](auto& ar) {
    std::string json = job_to_json(job);
    serialize_fields(ar, json);
  });
}

JobParams decode_job(std::string_view body) {
  std::string json;
  decode(MessageKind::job, body, [&](auto& ar) { serialize_fields(ar, json); });
  // The job file's own checks: a worker evaluates only a valid job.
  return job_from_json(json, "the job message");
}

std::string encode_task(const EvaluationTask& task) {
  return encode(MessageKind::task, [&](auto& ar) { serialize_fields(ar, task); });
}

EvaluationTask decode_task(std::string_view body) {
  EvaluationTask task;
  decode(MessageKind::task, body, [&](auto& ar) { serialize_fields(ar, task); });
  const int descriptor = static_cast<int>(task.descriptor);
  if (descriptor < 0 || static_cast<std::size_t>(descriptor) >= descriptor_shapes().size())
    throw MessageError("task message: unknown descriptor " + std::to_string(descriptor));
  return task;
}

std::string encode_result(const EvaluationOutcome& outcome) {
  return encode(MessageKind::result, [&](auto& ar) { serialize_fields(ar, outcome); });
}

EvaluationOutcome decode_result(std::string_view body) {
  EvaluationOutcome outcome;
  decode(MessageKind::result, body, [&](auto& ar) { serialize_fields(ar, outcome); });
  return outcome;
}

std::string encode_trajectory(const TrajectoryTask& task) {
  return encode(MessageKind::trajectory, [&](auto& ar) { serialize_fields(ar, task); });
}

TrajectoryTask decode_trajectory(std::string_view body) {
  TrajectoryTask task;
  decode(MessageKind::trajectory, body, [&](auto& ar) { serialize_fields(ar, task); });
  return task;
}

std::string encode_trajectory_done(const std::string& problem) {
  return encode(MessageKind::trajectory_done, [&](auto& ar) { serialize_fields(ar, problem); });
}

std::string decode_trajectory_done(std::string_view body) {
  std::string problem;
  decode(MessageKind::trajectory_done, body, [&](auto& ar) { serialize_fields(ar, problem); });
  return problem;
}

std::string encode_shutdown() {
  return encode(MessageKind::shutdown, [](auto&) {});
}

void decode_shutdown(std::string_view body) {
  decode(MessageKind::shutdown, body, [](auto&) {});
}

}  // namespace benthic
