// The pvbatch script shipped for users (jobs/scripts/paraview_render.py) renders a trajectory that
// `benthic simulate --record` wrote (a growing organism): one PNG per chosen frame, of the requested size, not of one
// colour. Skipped when ParaView (pvbatch) or Xvfb is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/store_testing.hpp"

namespace benthic {
namespace {

std::string text_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ParaviewRenderScript, PvbatchDrawsTheChosenFrames) {
  if (std::system("command -v pvbatch > /dev/null 2>&1 && command -v Xvfb > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ParaView (pvbatch) or Xvfb is not installed";
  const test::TempDirectory dir;
  const std::filesystem::path h5 = std::filesystem::absolute(dir / "organism.h5");
  std::ostringstream record;
  record << BENTHIC_BINARY_DIR << "/jobs/benthic simulate " << BENTHIC_SOURCE_DIR
         << "/tests/data/genomes/grower_hundred.json --set world.duration=12 --record '" << h5.string()
         << "' > '" << (dir / "simulate.log").string() << "' 2>&1";
  ASSERT_EQ(std::system(record.str().c_str()), 0) << text_of(dir / "simulate.log");
  const std::filesystem::path out = dir / "pictures";
  std::ostringstream command;
  command << "HDF5_USE_FILE_LOCKING=FALSE " << BENTHIC_SOURCE_DIR
          << "/tests/paraview/with_xvfb.sh pvbatch " << BENTHIC_SOURCE_DIR
          << "/jobs/scripts/paraview_render.py '" << (dir / "organism.xmf").string() << "' --out '"
          << out.string() << "' --frames 2 --resolution 640x360 > '"
          << (dir / "render.log").string() << "' 2>&1";
  ASSERT_EQ(std::system(command.str().c_str()), 0) << text_of(dir / "render.log");
  for (const char* name : {"frame-00000.png", "frame-00001.png"}) {
    const std::filesystem::path png = out / name;
    ASSERT_TRUE(std::filesystem::exists(png)) << text_of(dir / "render.log");
    std::ostringstream check;
    check << "/usr/bin/python3 -c \"import sys; from PIL import Image; "
             "im = Image.open(sys.argv[1]).convert('RGB'); "
             "sys.exit(0 if im.size == (640, 360) and len(set(im.getdata())) > 2 else 1)\" '"
          << png.string() << "'";
    EXPECT_EQ(std::system(check.str().c_str()), 0) << name << ": wrong size or one colour";
  }
}

}  // namespace
}  // namespace benthic
