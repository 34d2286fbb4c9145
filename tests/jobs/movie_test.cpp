// `benthic replay --movie` on a small real experiment: an MP4 (ffmpeg) and a GIF of the
// organism's development, with more than one frame, one frame size, and frames that change (the
// organism develops, the time in the corner counts). The MP4 is skipped where ffmpeg is missing.
#include "jobs/shared_experiment.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace benthic {
namespace {

namespace fs = std::filesystem;

using test::capture;
using test::kBenthic;

const fs::path& experiment() {
  static const fs::path dir = test::shared_experiment("movie", [](const fs::path& d) {
    test::run_job(d,
                  "preset = \"paper\"\n[experiment]\nname = \"tiny\"\n"
                  "conditions = [\"survival\"]\nruns_per_condition = 1\n"
                  "[evolution]\npopulation = 8\ngenerations = 3\n"
                  "[world]\nduration = 20.0\nmax_cells = 40\n"
                  "[output]\ntrajectory_every = 0\nframe_interval = 300\n");
  });
  return dir;
}

// "frames width height changes": the movie's frame count, size, and whether its first and last
// frames differ, read with Pillow (GIF) or ffmpeg (MP4: its first and last frames as PNG).
std::string describe(const fs::path& movie) {
  const std::string script =
      "import sys, subprocess, tempfile, os\n"
      "from PIL import Image, ImageChops\n"
      "p = sys.argv[1]\n"
      "if p.endswith('.gif'):\n"
      "    im = Image.open(p); n = im.n_frames; first = im.convert('RGB').copy()\n"
      "    im.seek(n - 1); last = im.convert('RGB')\n"
      "else:\n"
      "    d = tempfile.mkdtemp()\n"
      "    subprocess.run(['ffmpeg', '-v', 'error', '-i', p, os.path.join(d, 'f%05d.png')], "
      "check=True)\n"
      "    names = sorted(os.listdir(d)); n = len(names)\n"
      "    first = Image.open(os.path.join(d, names[0])).convert('RGB')\n"
      "    last = Image.open(os.path.join(d, names[-1])).convert('RGB')\n"
      "print(n, first.size[0], first.size[1], ImageChops.difference(first, last).getbbox() is not "
      "None)\n";
  std::ofstream(experiment() / "describe.py") << script;
  int status = 0;
  return capture("/usr/bin/python3 " + (experiment() / "describe.py").string() + " " +
                     movie.string() + " 2>&1",
                 status);
}

TEST(Movie, ReplayMakesAGifAndAnMp4OfTheDevelopment) {
  int status = 0;
  capture("command -v ffmpeg > /dev/null", status);
  const bool ffmpeg = status == 0;
  // The GIF through `benthic replay --movie`, the MP4 by the script on the same trajectory.
  const fs::path gif = experiment() / "organism.gif", mp4 = experiment() / "organism.mp4";
  const fs::path trajectory = experiment() / "organism.h5";
  fs::remove(gif);
  fs::remove(mp4);
  const std::string out =
      capture(kBenthic + " replay " + (experiment() / "out/runs/survival-1.h5").string() +
                  " --out " + trajectory.string() + " --movie " + gif.string() + " --fps 8 2>&1",
              status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("movie      " + gif.string()), std::string::npos) << out;
  if (ffmpeg) {
    const std::string made =
        capture("/usr/bin/python3 " BENTHIC_SOURCE_DIR "/jobs/scripts/organism_movie.py " +
                    trajectory.string() + " --out " + mp4.string() + " 2>&1",
                status);
    ASSERT_EQ(status, 0) << made;
  } else {
    std::printf("ffmpeg is not installed: no MP4\n");
  }
  for (const fs::path& movie : {gif, mp4}) {
    if (movie == mp4 && !ffmpeg) continue;
    ASSERT_TRUE(fs::exists(movie)) << movie;
    const std::string described = describe(movie);
    int frames = 0, width = 0, height = 0;
    char changes[8] = {};
    ASSERT_EQ(std::sscanf(described.c_str(), "%d %d %d %7s", &frames, &width, &height, changes), 4)
        << described;
    EXPECT_GT(frames, 5) << described;
    EXPECT_EQ(width, 1000) << described;
    EXPECT_EQ(height, 500) << described;
    EXPECT_STREQ(changes, "True") << described;
  }
  // A movie must be .mp4 or .gif.
  const std::string refused =
      capture(kBenthic + " replay " + (experiment() / "out/runs/survival-1.h5").string() +
                  " --out " + (experiment() / "o.h5").string() + " --movie " +
                  (experiment() / "o.avi").string() + " 2>&1",
              status);
  EXPECT_NE(status, 0);
  EXPECT_NE(refused.find("must end in .mp4 or .gif"), std::string::npos) << refused;
}

}  // namespace
}  // namespace benthic
