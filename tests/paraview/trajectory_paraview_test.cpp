// A real ParaView (5.11, Xdmf3 reader) opens the trajectories benthic writes: every frame's time,
// points, Polyvertex cells and node arrays as stored. Records a growing organism's trajectory,
// then runs tests/paraview/trajectory_paraview_test.py with /usr/bin/python3 (which imports
// paraview.simple). Skipped when ParaView (pvbatch) is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/genomes.hpp"
#include "io/genome_file.hpp"
#include "io/job_file.hpp"
#include "io/store_testing.hpp"
#include "io/trajectory_file.hpp"

namespace benthic {
namespace {

bool paraview_available() {
  return std::system(
             "command -v pvbatch > /dev/null 2>&1 && /usr/bin/python3 -c "
             "'import paraview.simple, h5py' > /dev/null 2>&1") == 0;
}

TEST(TrajectoryParaview, ParaviewReadsEveryFrameAsStored) {
  if (!paraview_available())
    GTEST_SKIP() << "ParaView (pvbatch, python3-paraview) is not installed";
  const test::TempDirectory dir;
  JobParams job = job_params(Preset::paper);
  job.world.world.duration = 12;
  job.world.world.max_cells = 20;
  const Genome genome = test::genome_favouring({Output::d0}, job.world.grn);
  const TrajectoryInfo info{
      job_to_json(job), genome_to_json(genome), "nm0-1", 0, GenomeId{1}, 12.0, "test"};
  const std::filesystem::path h5 = std::filesystem::absolute(dir / "gen-00000.h5");
  const SimulationResult result = record_trajectory(h5, job.world, genome, 100, info);
  ASSERT_GT(result.max_cells, 1) << "the organism should grow";

  std::ostringstream command;
  command << "HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 " << BENTHIC_SOURCE_DIR
          << "/tests/paraview/trajectory_paraview_test.py '" << xdmf_path(h5).string() << "' > '"
          << (dir / "paraview.log").string() << "' 2>&1";
  const int status = std::system(command.str().c_str());
  std::ifstream log(dir / "paraview.log");
  EXPECT_EQ(status, 0) << std::string(std::istreambuf_iterator<char>(log), {});
}

}  // namespace
}  // namespace benthic
