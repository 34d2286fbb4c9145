// `benthic report` on a small real experiment, rendered for real: the page is one file with no
// reference outside itself (every image a data URI), and headless Chromium (Debian's `chromium`)
// opens it, loads every image (the page's own script counts them into the DOM), and takes a
// screenshot that is not blank. Skipped when Chromium is not installed (tools/install-deps.sh
// --test-tools installs it).
#include "jobs/shared_experiment.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

namespace benthic {
namespace {

namespace fs = std::filesystem;

using test::capture;
using test::kBenthic;

const fs::path& experiment() {
  static const fs::path dir = test::shared_experiment("report", [](const fs::path& d) {
    test::run_job(d,
                  "preset = \"paper\"\n[experiment]\nname = \"tiny\"\n"
                  "conditions = [\"survival\", \"nm0\"]\nruns_per_condition = 2\n"
                  "[evolution]\npopulation = 8\ngenerations = 3\n"
                  "[novelty]\nk = 4\n[world]\nduration = 30.0\nmax_cells = 30\n"
                  "[output]\ntrajectory_every = 0\nframe_interval = 300\n");
    int status = 0;
    const std::string out =
        capture(kBenthic + " report " + (d / "out").string() + " --out " +
                    (d / "report.html").string() + " --files " + (d / "files").string() + " 2>&1",
                status);
    EXPECT_EQ(status, 0) << out;
  });
  return dir;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Report, OnePageThatReferencesNothingOutsideItself) {
  const std::string page = read(experiment() / "report.html");
  ASSERT_GT(page.size(), 10000u);
  std::size_t images = 0;
  const std::regex src(R"re(src="([^"]{0,40}))re");
  for (auto it = std::sregex_iterator(page.begin(), page.end(), src); it != std::sregex_iterator();
       ++it) {
    EXPECT_EQ((*it)[1].str().rfind("data:image/png;base64,", 0), 0u) << (*it)[1];
    ++images;
  }
  // survival, final, archive, two descriptor figures; per group a lineage figure and pictures.
  EXPECT_GE(images, 9u);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  for (const char* part : {"Pairwise tests at generation 2", "Best organism of each group",
                           "Experiments and their jobs", "paired by seed", "[experiment]"})
    EXPECT_NE(page.find(part), std::string::npos) << part;
}

TEST(Report, ChromiumLoadsEveryImageAndTheScreenshotIsNotBlank) {
  int status = 0;
  capture("command -v chromium > /dev/null", status);
  if (status != 0) GTEST_SKIP() << "chromium is not installed (tools/install-deps.sh --test-tools)";
  const std::string url = "file://" + fs::absolute(experiment() / "report.html").string();
  const std::string flags = " --headless --no-sandbox --disable-gpu --hide-scrollbars ";
  const std::string dom =
      capture("timeout 120 chromium" + flags + "--dump-dom '" + url + "' 2>/dev/null", status);
  ASSERT_EQ(status, 0);
  std::smatch counts;
  ASSERT_TRUE(std::regex_search(
      dom, counts, std::regex(R"re(data-images-loaded="(\d+)" data-images-total="(\d+)")re")))
      << dom.substr(0, 500);
  EXPECT_EQ(counts[1].str(), counts[2].str()) << "broken images";
  EXPECT_GE(std::stoi(counts[2].str()), 9);
  const fs::path shot = experiment() / "screenshot.png";
  fs::remove(shot);
  capture("timeout 120 chromium" + flags + "--window-size=1200,3000 --screenshot=" + shot.string() +
              " '" + url + "' > /dev/null 2>&1",
          status);
  ASSERT_TRUE(fs::exists(shot));
  // Not blank: a good share of the pixels are not the white background, in many colours.
  const std::string measured = capture(
      "/usr/bin/python3 -c 'import sys; from PIL import Image; "
      "im = Image.open(sys.argv[1]).convert(\"RGB\"); px = list(im.getdata()); "
      "ink = sum(1 for p in px if p != (255, 255, 255)); "
      "print(ink / len(px), len(set(px)))' " +
          shot.string(),
      status);
  ASSERT_EQ(status, 0) << measured;
  std::istringstream in(measured);
  double ink = 0;
  std::size_t colours = 0;
  ASSERT_TRUE(in >> ink >> colours) << measured;
  EXPECT_GT(ink, 0.05) << measured;
  EXPECT_GT(colours, 100u) << measured;
}

}  // namespace
}  // namespace benthic
