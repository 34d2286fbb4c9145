// Trajectories: frames stored as recorded, a replay from the stored genome and job gives the same
// frames, and the XDMF file references datasets that exist with the shapes it declares.
#include "io/store/trajectory_file.hpp"
#include "io/recorded_trajectory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "engine/genomes.hpp"
#include "io/genome/genome_file.hpp"
#include "io/h5/file.hpp"
#include "io/job/job_file.hpp"
#include "io/store_testing.hpp"

namespace benthic {
namespace {

using ::testing::HasSubstr;

struct Replay {
  JobParams job = job_params(Preset::paper);
  Genome genome;
  TrajectoryInfo info;
  Replay() {
    job.world.simulation.duration = 12;
    job.world.simulation.max_cells = 20;
    genome = test::genome_favouring({Output::d0}, job.world.grn);
    info = {job_to_json(job), genome_to_json(genome), "nm0-1", 3, GenomeId{17}, 12.0, "0.1.0"};
  }
};

constexpr int kInterval = 100;

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(TrajectoryFile, FramesAreStoredAsRecordedAtTheInterval) {
  const test::TempDirectory dir;
  const Replay r;
  const SimulationResult result =
      test::record_trajectory(dir / "t.h5", r.job.world, r.genome, kInterval, r.info);
  const Trajectory t = read_trajectory(dir / "t.h5");
  EXPECT_EQ(t.info, r.info);
  EXPECT_EQ(t.interval, kInterval);
  // The initial state, every interval-th step, and the final state.
  const int expected = 1 + result.steps / kInterval + (result.steps % kInterval != 0 ? 1 : 0);
  ASSERT_EQ(static_cast<int>(t.frames.size()), expected);
  EXPECT_EQ(t.frames.front().step, 0);
  EXPECT_EQ(t.frames.back().step, result.steps);
  for (std::size_t f = 1; f < t.frames.size(); ++f) {
    EXPECT_GT(t.frames[f].step, t.frames[f - 1].step);
    EXPECT_GT(t.frames[f].clock, t.frames[f - 1].clock);
  }
  std::set<std::int32_t> born;
  std::size_t most = 0;
  for (const TrajectoryFrame& frame : t.frames) {
    most = std::max(most, frame.id.size());
    for (std::size_t i = 0; i < frame.id.size(); ++i) {
      // A cell's parent is the seed's "none" or a cell that existed before it.
      EXPECT_TRUE(frame.parent[i] == -1 || born.count(frame.parent[i]) ||
                  frame.parent[i] < frame.id[i]);
      born.insert(frame.id[i]);
      for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(frame.position[3 * i + k]));
      EXPECT_GT(frame.radius[i], 0);
      EXPECT_LE(frame.state[i], 1);
    }
  }
  EXPECT_EQ(static_cast<int>(most), std::max(result.max_cells, 1));
  EXPECT_GT(most, 1u) << "the organism should grow, so that frames of several cells are tested";
}

TEST(TrajectoryFile, TheStoredGenomeAndJobReplayTheSameFrames) {
  const test::TempDirectory dir;
  const Replay r;
  test::record_trajectory(dir / "a.h5", r.job.world, r.genome, kInterval, r.info);
  const Trajectory a = read_trajectory(dir / "a.h5");
  const JobParams job = job_from_json(a.info.job_json);
  const Genome genome = genome_from_json(a.info.genome_json, job.world.grn);
  EXPECT_EQ(genome, r.genome);
  test::record_trajectory(dir / "b.h5", job.world, genome, a.interval, a.info);
  const Trajectory b = read_trajectory(dir / "b.h5");
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    EXPECT_EQ(a.frames[f].position, b.frames[f].position) << "frame " << f;
    EXPECT_EQ(a.frames[f].id, b.frames[f].id);
    EXPECT_EQ(a.frames[f].light, b.frames[f].light);
  }
}

TEST(TrajectoryFile, XdmfReferencesDatasetsThatExistWithTheDeclaredShapes) {
  const test::TempDirectory dir;
  const Replay r;
  test::record_trajectory(dir / "gen-00003.h5", r.job.world, r.genome, kInterval, r.info);
  const Trajectory t = read_trajectory(dir / "gen-00003.h5");
  const std::string xmf = text_of(xdmf_path(dir / "gen-00003.h5"));
  EXPECT_THAT(xmf, HasSubstr("CollectionType=\"Temporal\""));
  EXPECT_THAT(xmf, HasSubstr("TopologyType=\"Polyvertex\""));
  EXPECT_THAT(xmf, HasSubstr("GeometryType=\"XYZ\""));

  const h5::File file = h5::File::open(dir / "gen-00003.h5", h5::Access::read_only);
  const std::regex item(
      "<DataItem Dimensions=\"([0-9 ]+)\" NumberType=\"(\\w+)\" Precision=\"([0-9])\" "
      "Format=\"HDF\">([^:<]+):([^<]+)</DataItem>");
  std::size_t references = 0;
  for (auto it = std::sregex_iterator(xmf.begin(), xmf.end(), item); it != std::sregex_iterator();
       ++it) {
    const std::smatch& m = *it;
    ++references;
    EXPECT_EQ(m[4].str(), "gen-00003.h5");  // beside the XDMF file, by its bare name
    std::string path = m[5].str();
    const std::size_t slash = path.rfind('/');
    const h5::Dataset dataset =
        file.open_group(path.substr(0, slash)).open_dataset(path.substr(slash + 1));
    std::vector<hsize_t> declared;
    std::istringstream dims(m[1].str());
    for (hsize_t d; dims >> d;) declared.push_back(d);
    EXPECT_EQ(dataset.shape(), declared) << path;
    const std::string type = dataset.stored_type();
    const std::string expected_type = (m[2].str() == "Float"   ? "float"
                                       : m[2].str() == "UChar" ? "uint"
                                                               : "int") +
                                      std::to_string(8 * std::stoi(m[3].str()));
    EXPECT_EQ(type, expected_type) << path;
    if (path.ends_with("/connectivity")) {
      const std::vector<std::int32_t> connectivity = dataset.read<std::int32_t>();
      for (std::size_t i = 0; i < connectivity.size(); ++i)
        EXPECT_EQ(connectivity[i], static_cast<std::int32_t>(i));
    }
  }
  // Per frame with cells: connectivity, geometry and six node attributes.
  std::vector<double> clocks;
  for (const TrajectoryFrame& frame : t.frames)
    if (!frame.id.empty()) clocks.push_back(frame.clock);
  EXPECT_EQ(references, 8 * clocks.size());
  const std::regex time("<Time Value=\"([^\"]+)\"/>");
  std::vector<double> times;
  for (auto it = std::sregex_iterator(xmf.begin(), xmf.end(), time); it != std::sregex_iterator();
       ++it)
    times.push_back(std::stod((*it)[1].str()));
  EXPECT_EQ(times, clocks);  // written with 17 digits: read back exactly
}

TEST(TrajectoryFile, AnUnfinishedWriterLeavesNoFile) {
  const test::TempDirectory dir;
  const Replay r;
  {
    TrajectoryWriter writer(dir / "t.h5", kInterval, r.info);
    simulate(r.job.world, r.genome, &writer);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(TrajectoryFile, FramesWithoutCellsStayOutOfTheXdmf) {
  const std::string xmf = trajectory_xdmf("t.h5", {0, 30, 60}, {0.0, 0.2, 0.4}, {1, 0, 0});
  std::size_t grids = 0;
  for (std::size_t at = xmf.find("GridType=\"Uniform\""); at != std::string::npos;
       at = xmf.find("GridType=\"Uniform\"", at + 1))
    ++grids;
  EXPECT_EQ(grids, 1u);
}

}  // namespace
}  // namespace benthic
