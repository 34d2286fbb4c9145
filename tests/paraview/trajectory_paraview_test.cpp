// A real ParaView (5.11, Xdmf3 reader) opens the trajectories benthic writes: every frame's time,
// points, Polyvertex cells and node arrays as stored. Records a growing organism's trajectory,
// then runs tests/paraview/trajectory_paraview_test.py with /usr/bin/python3 (which imports
// paraview.simple). Skipped when ParaView (pvbatch) is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/genomes.hpp"
#include "io/genome/genome_file.hpp"
#include "io/job/job_file.hpp"
#include "io/recorded_trajectory.hpp"
#include "io/store/trajectory_file.hpp"
#include "io/store_testing.hpp"

namespace benthic {
namespace {

bool paraview_available() {
  return std::system(
             "command -v pvbatch > /dev/null 2>&1 && /usr/bin/python3 -c "
             "'import paraview.simple, h5py' > /dev/null 2>&1") == 0;
}

bool xvfb_available() {
  return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Records a growing organism's trajectory in `dir`; returns the .h5 file's absolute path.
std::filesystem::path record_growing_organism(const test::TempDirectory& dir) {
  JobParams job = job_params(Preset::paper);
  job.world.simulation.duration = 12;
  job.world.simulation.max_cells = 20;
  const Genome genome = test::genome_favouring({Output::d0}, job.world.grn);
  const TrajectoryInfo info{
      job_to_json(job), genome_to_json(genome), "nm0-1", 0, GenomeId{1}, 12.0, "test"};
  const std::filesystem::path h5 = std::filesystem::absolute(dir / "gen-00000.h5");
  const SimulationResult result = test::record_trajectory(h5, job.world, genome, 100, info);
  EXPECT_GT(result.max_cells, 1) << "the organism should grow";
  return h5;
}

TEST(TrajectoryParaview, ParaviewReadsEveryFrameAsStored) {
  if (!paraview_available())
    GTEST_SKIP() << "ParaView (pvbatch, python3-paraview) is not installed";
  const test::TempDirectory dir;
  const std::filesystem::path h5 = record_growing_organism(dir);

  std::ostringstream command;
  command << "HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 " << BENTHIC_SOURCE_DIR
          << "/tests/paraview/trajectory_paraview_test.py '" << xdmf_path(h5).string() << "' > '"
          << (dir / "paraview.log").string() << "' 2>&1";
  EXPECT_EQ(std::system(command.str().c_str()), 0) << text_of(dir / "paraview.log");
}

TEST(TrajectoryParaview, PvbatchRendersTheLastFrameToAPicture) {
  if (!paraview_available() || !xvfb_available())
    GTEST_SKIP() << "ParaView (pvbatch) or Xvfb is not installed";
  const test::TempDirectory dir;
  const std::filesystem::path h5 = record_growing_organism(dir);
  const std::filesystem::path png = std::filesystem::absolute(dir / "organism.png");

  // tests/paraview/with_xvfb.sh gives pvbatch an X server of its own.
  std::ostringstream command;
  command << "HDF5_USE_FILE_LOCKING=FALSE " << BENTHIC_SOURCE_DIR
          << "/tests/paraview/with_xvfb.sh pvbatch " << BENTHIC_SOURCE_DIR
          << "/tests/paraview/trajectory_paraview_render.py '" << xdmf_path(h5).string() << "' '"
          << png.string() << "' > '" << (dir / "render.log").string() << "' 2>&1";
  const int status = std::system(command.str().c_str());
  const std::string logs = text_of(dir / "render.log");
  ASSERT_EQ(status, 0) << logs;
  ASSERT_TRUE(std::filesystem::exists(png)) << logs;
  EXPECT_EQ(text_of(png).substr(0, 8), "\x89PNG\r\n\x1a\n");
  // Not a blank picture: the organism's spheres make more than one colour.
  std::ostringstream colours;
  colours << "/usr/bin/python3 -c \"import matplotlib.image as m, numpy as n, sys; "
             "p = m.imread(sys.argv[1]); "
             "sys.exit(0 if len(n.unique(p.reshape(-1, p.shape[-1]), axis=0)) > 2 else 1)\" '"
          << png.string() << "'";
  EXPECT_EQ(std::system(colours.str().c_str()), 0) << "the picture has a single colour";
}

}  // namespace
}  // namespace benthic
