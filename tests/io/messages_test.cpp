#include "io/messages.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <sstream>

#include <boost/archive/binary_oarchive.hpp>

#include "io/job/job_file.hpp"

namespace benthic {
namespace {

using ::testing::HasSubstr;

Genome sample_genome() {
  Genome g;
  for (int i = 0; i < 9; ++i) g.inputs.push_back({i, 32 - i, i * 3 % 33});
  for (int i = 0; i < kOutputs; ++i) g.outputs.push_back({i + 1, i, 32});
  g.regulatory = {{0, 0, 0}, {32, 32, 32}, {7, 19, 4}};
  g.beta = std::nextafter(0.5, 1.0);  // a value whose last bit matters
  g.delta = std::nextafter(2.0, 0.0);
  return g;
}

EvaluationTask sample_task() {
  return {41, GenomeId{(std::uint64_t{1} << 63) + 5}, sample_genome(), Descriptor::nm2, 2000};
}

// Bit patterns, so that NaN compares equal to itself and -0.0 differs from 0.0.
std::vector<std::uint64_t> bits(const std::vector<double>& values) {
  std::vector<std::uint64_t> out;
  for (double v : values) out.push_back(std::bit_cast<std::uint64_t>(v));
  return out;
}

TEST(Messages, KindsAreDistinctPositiveTagsWithNames) {
  EXPECT_EQ(static_cast<int>(MessageKind::job), 1);
  EXPECT_EQ(static_cast<int>(MessageKind::task), 2);
  EXPECT_EQ(static_cast<int>(MessageKind::result), 3);
  EXPECT_EQ(static_cast<int>(MessageKind::shutdown), 4);
  EXPECT_EQ(enum_name(MessageKind::shutdown), "shutdown");
}

TEST(Messages, TaskRoundTripKeepsEveryFieldAndBit) {
  const EvaluationTask task = sample_task();
  const EvaluationTask back = decode_task(encode_task(task));
  EXPECT_EQ(back.run, task.run);
  EXPECT_EQ(back.genome_id, task.genome_id);  // a 64-bit id is not narrowed
  EXPECT_EQ(back.genome, task.genome);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.genome.beta),
            std::bit_cast<std::uint64_t>(task.genome.beta));
  EXPECT_EQ(back.descriptor, Descriptor::nm2);
  EXPECT_EQ(back.descriptor_dimension, 2000u);
}

TEST(Messages, TrajectoryRoundTripKeepsTheTaskAndTheAnswer) {
  TrajectoryTask task;
  task.path = "/results/x/trajectories/nm0-1/gen-00049.h5";
  task.interval = 7;
  task.info = {"{\"job\": 1}", "{\"genome\": 2}", "nm0-1", 49, GenomeId{12}, 41.5, "0.2.0"};
  task.genome = sample_genome();
  const TrajectoryTask back = decode_trajectory(encode_trajectory(task));
  EXPECT_EQ(back.path, task.path);
  EXPECT_EQ(back.interval, task.interval);
  EXPECT_EQ(back.info, task.info);
  EXPECT_EQ(back.genome, task.genome);
  EXPECT_EQ(decode_trajectory_done(encode_trajectory_done("")), "");
  EXPECT_EQ(decode_trajectory_done(encode_trajectory_done("rank 2: no space")), "rank 2: no space");
  EXPECT_THROW(decode_trajectory(encode_trajectory_done("")), MessageError);
}

TEST(Messages, ResultRoundTripKeepsNonFiniteValuesAndTheFailureReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EvaluationOutcome outcome{3, GenomeId{17}, {}};
  outcome.evaluation.survival = 41.700000000000003;
  outcome.evaluation.descriptor = {nan, -0.0, inf, -inf, std::numeric_limits<double>::denorm_min()};
  outcome.evaluation.failed = true;
  outcome.evaluation.failure_reason = "rank 2: evaluation threw: \xce\xbb < 0";
  outcome.evaluation.seconds = 0.125;
  const EvaluationOutcome back = decode_result(encode_result(outcome));
  EXPECT_EQ(back.run, 3u);
  EXPECT_EQ(back.genome_id, GenomeId{17});
  EXPECT_EQ(back.evaluation.survival, outcome.evaluation.survival);
  EXPECT_EQ(bits(back.evaluation.descriptor), bits(outcome.evaluation.descriptor));
  EXPECT_TRUE(back.evaluation.failed);
  EXPECT_EQ(back.evaluation.failure_reason, outcome.evaluation.failure_reason);
  EXPECT_EQ(back.evaluation.seconds, 0.125);
}

TEST(Messages, JobRoundTripGivesTheSameResolvedJob) {
  const JobParams job =
      parse_job(
          "preset = \"original-2016\"\n[world]\nduration = 20.5\n[evolution]\npopulation = 30\n",
          "test job")
          .params;
  const JobParams back = decode_job(encode_job(job));
  EXPECT_EQ(job_to_json(back), job_to_json(job));
  EXPECT_EQ(back.preset, Preset::original_2016);
  EXPECT_EQ(back.world.simulation.duration, 20.5);
}

TEST(Messages, ShutdownHasAnEmptyBodyThatDecodes) {
  EXPECT_NO_THROW(decode_shutdown(encode_shutdown()));
}

TEST(Messages, ABodyReadAsAnotherKindIsRefusedNamingTheKind) {
  try {
    decode_task(encode_result(EvaluationOutcome{}));
    FAIL() << "a result body was accepted as a task";
  } catch (const MessageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("task message"));
  }
  EXPECT_THROW(decode_result(encode_task(sample_task())), MessageError);
  EXPECT_THROW(decode_shutdown(encode_task(sample_task())), MessageError);
}

TEST(Messages, EveryTruncationOfABodyIsAMessageErrorNotACrash) {
  const std::string body = encode_task(sample_task());
  for (std::size_t size = 0; size < body.size(); ++size)
    EXPECT_THROW(decode_task(std::string_view(body).substr(0, size)), MessageError) << size;
}

TEST(Messages, GarbageIsAMessageError) {
  EXPECT_THROW(decode_result("not an archive at all, just some text of a certain length"),
               MessageError);
  EXPECT_THROW(decode_job(""), MessageError);
}

TEST(Messages, AnotherFormatVersionIsRefusedWithAnExplanation) {
  std::ostringstream bytes(std::ios::binary);
  {
    boost::archive::binary_oarchive ar(bytes, boost::archive::no_header);
    std::uint32_t version = kMessageFormatVersion + 1;
    int kind = static_cast<int>(MessageKind::shutdown);
    serialize_fields(ar, version, kind);
  }
  try {
    decode_shutdown(bytes.str());
    FAIL() << "a foreign format version was accepted";
  } catch (const MessageError& e) {
    EXPECT_THAT(e.what(), HasSubstr("same benthic"));
  }
}

TEST(Messages, AnUnknownDescriptorIsRefused) {
  EvaluationTask task = sample_task();
  task.descriptor = static_cast<Descriptor>(9);
  EXPECT_THROW(decode_task(encode_task(task)), MessageError);
}

TEST(Messages, AnInvalidJobIsRefusedByTheJobFileChecks) {
  JobParams job = job_params(Preset::paper);
  job.evo.evolution.population = -3;
  EXPECT_THROW(decode_job(encode_job(job)), JobFileError);
}

}  // namespace
}  // namespace benthic
