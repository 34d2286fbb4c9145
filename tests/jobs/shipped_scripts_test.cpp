// Where benthic finds its Python scripts (beside its own executable, never the source tree) and
// which interpreter runs them: BENTHIC_PYTHON, else the first python3 on PATH that has h5py and
// matplotlib, else /usr/bin/python3.
#include "jobs/cli/shipped_scripts.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace benthic {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A fake python3 in a directory of its own, running `body` (a shell script).
fs::path fake_python(const fs::path& dir, const std::string& body) {
  fs::create_directories(dir);
  const fs::path python = dir / "python3";
  std::ofstream(python) << "#!/bin/sh\n" << body << "\n";
  ::chmod(python.c_str(), 0755);
  return python;
}

bool system_python_has_the_modules() {
  return std::system("/usr/bin/python3 -c 'import h5py, matplotlib' > /dev/null 2>&1") == 0;
}

class ShippedScripts : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ =
        fs::path(BENTHIC_BINARY_DIR) / "tests" / ("shipped_scripts_" + std::to_string(getpid()));
    fs::create_directories(work_);
    const char* path = std::getenv("PATH");
    path_ = path ? path : "";
    unsetenv("BENTHIC_PYTHON");
  }
  void TearDown() override {
    setenv("PATH", path_.c_str(), 1);
    unsetenv("BENTHIC_PYTHON");
    fs::remove_all(work_);
  }
  fs::path work_;
  std::string path_;
};

TEST_F(ShippedScripts, AreFoundBesideTheExecutableInTheBuildTree) {
  const fs::path scripts = scripts_directory();
  EXPECT_TRUE(fs::exists(scripts / "plot_runs.py")) << scripts;
  EXPECT_TRUE(fs::exists(scripts / "draw_organism.py")) << scripts;
  EXPECT_NE(fs::weakly_canonical(scripts), fs::weakly_canonical(BENTHIC_SOURCE_DIR "/jobs"));
}

TEST_F(ShippedScripts, BenthicPythonWins) {
  setenv("BENTHIC_PYTHON", "/opt/my/python3", 1);
  EXPECT_EQ(python_interpreter(), "/opt/my/python3");
}

TEST_F(ShippedScripts, APython3WithoutTheModulesIsPassedOver) {
  if (!system_python_has_the_modules()) GTEST_SKIP() << "/usr/bin/python3 lacks h5py or matplotlib";
  // It answers the probe "h5py": that module is missing.
  fake_python(work_ / "bare", "echo h5py");
  setenv("PATH", (work_ / "bare").c_str(), 1);
  EXPECT_EQ(python_interpreter(), "/usr/bin/python3");
}

TEST_F(ShippedScripts, TheFirstPython3OnPathThatHasTheModulesIsChosen) {
  if (!system_python_has_the_modules()) GTEST_SKIP() << "/usr/bin/python3 lacks h5py or matplotlib";
  fake_python(work_ / "bare", "echo h5py matplotlib");
  const fs::path good = fake_python(work_ / "good", "exec /usr/bin/python3 \"$@\"");
  setenv("PATH", ((work_ / "bare").string() + ":" + (work_ / "good").string()).c_str(), 1);
  EXPECT_EQ(python_interpreter(), good.string());
  EXPECT_THAT(python_script_command("plot_runs.py"), HasSubstr(good.string()));
  EXPECT_THAT(python_script_command("plot_runs.py"),
              HasSubstr("/share/benthic/scripts/plot_runs.py"));
}

}  // namespace
}  // namespace benthic
