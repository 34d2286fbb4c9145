// `benthic replay` on a small real experiment made by the test with the built executable: the
// replayed survival and descriptor equal the stored ones bit for bit (the best of the last
// generation and of generation 0, a chosen genome id), the trajectory matches the run's own, a
// tampered run file is reported as different, bad choices get clear errors, --png draws.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/h5/file.hpp"
#include "io/store/run_file.hpp"
#include "io/store_testing.hpp"
#include "io/store/trajectory_file.hpp"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kBenthic = BENTHIC_BINARY_DIR "/jobs/benthic";
constexpr int kFrameInterval = 50;
constexpr int kGenerations = 3;

struct Outcome {
  int status = -1;
  std::string out;  // stdout, and stderr too unless it was sent elsewhere
};

Outcome run(const std::string& command, bool merge_stderr = true) {
  Outcome o;
  const std::string line = command + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(line.c_str(), "r"), pclose);
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) o.out += buffer.data();
  const int raw = pclose(pipe.release());
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return o;
}

// One small experiment shared by the tests of this file (made once): a survival run (Nm0
// stored) and an nm2 run (2000-value images stored), every generation's best also replayed by the
// run itself into trajectories/.
const fs::path& experiment() {
  // Removed when the test program ends.
  static const test::TempDirectory dir("replay_experiment");
  [[maybe_unused]] static const bool made = [](const fs::path& d) {
    std::ofstream(d / "tiny.toml")
        << "preset = \"paper\"\n[experiment]\nname = \"tiny\"\n"
           "conditions = [\"survival\", \"nm2\"]\nruns_per_condition = 1\n"
           "[evolution]\npopulation = 8\ngenerations = "
        << kGenerations
        << "\n[novelty]\nk = 4\n[world]\nduration = 15.0\nmax_cells = 30\n"
           "[output]\ntrajectory_every = 1\nframe_interval = "
        << kFrameInterval << "\n";
    const Outcome o =
        run(kBenthic + " run " + (d / "tiny.toml").string() + " --out " + (d / "out").string());
    EXPECT_EQ(o.status, 0) << o.out;
    return true;
  }(dir.path());
  return dir.path();
}

fs::path run_file(const std::string& name) {
  return experiment() / "out" / "runs" / (name + ".h5");
}

std::vector<Individual> stored_generation(const fs::path& path, int generation) {
  return RunFile::open(path, h5::Access::read_only).generation(generation);
}

// The first of the best stored survivals, the rule replay states.
const Individual& best_of(const std::vector<Individual>& population) {
  return *std::max_element(population.begin(), population.end(),
                           [](const Individual& a, const Individual& b) {
                             return a.evaluation.survival < b.evaluation.survival;
                           });
}

std::uint64_t bits(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

std::vector<std::uint64_t> bits(const std::vector<double>& values) {
  std::vector<std::uint64_t> b;
  for (double v : values) b.push_back(bits(v));
  return b;
}

nlohmann::json replay_json(const std::string& arguments, int expected_status = 0) {
  const Outcome o = run(kBenthic + " replay " + arguments + " --json", false);
  EXPECT_EQ(o.status, expected_status) << arguments << "\n" << o.out;
  return nlohmann::json::parse(o.out);
}

// The replay of `expected` (stored in generation `generation`) equals it bit for bit, and its
// trajectory files hold a frame every kFrameInterval steps plus the final state.
void expect_exact_replay(const nlohmann::json& r, const Individual& expected, int generation,
                         const fs::path& out) {
  EXPECT_EQ(r["genome_id"].get<std::uint64_t>(), value_of(expected.id));
  EXPECT_EQ(r["generation"].get<int>(), generation);
  EXPECT_TRUE(r["identical"].get<bool>()) << r.dump(2);
  for (const char* which : {"replayed", "stored"}) {
    EXPECT_EQ(bits(r[which]["survival"].get<double>()), bits(expected.evaluation.survival))
        << which;
    EXPECT_EQ(bits(r[which]["descriptor"].get<std::vector<double>>()),
              bits(expected.evaluation.descriptor))
        << which;
    EXPECT_EQ(r[which]["failed"].get<bool>(), expected.evaluation.failed);
  }
  EXPECT_FALSE(expected.evaluation.descriptor.empty());

  ASSERT_TRUE(fs::exists(out));
  ASSERT_TRUE(fs::exists(xdmf_path(out)));
  const int steps = r["trajectory_simulation"]["steps"].get<int>();
  const int frames = 1 + steps / kFrameInterval + (steps % kFrameInterval != 0 ? 1 : 0);
  const Trajectory t = read_trajectory(out);
  EXPECT_EQ(static_cast<int>(t.frames.size()), frames);
  EXPECT_EQ(r["trajectory"]["frames"].get<int>(), frames);
  EXPECT_EQ(t.frames.back().step, steps);
  EXPECT_EQ(t.info.genome, expected.id);
  EXPECT_EQ(t.info.generation, generation);
  EXPECT_EQ(bits(t.info.survival), bits(expected.evaluation.survival));
}

TEST(Replay, BestOfTheLastGenerationIsReproducedBitForBit) {
  for (const std::string name : {"survival-1", "nm2-1"}) {
    SCOPED_TRACE(name);
    const fs::path out = experiment() / "replays" / (name + "-last.h5");
    const nlohmann::json r = replay_json(run_file(name).string() + " --out " + out.string());
    const std::vector<Individual> last = stored_generation(run_file(name), kGenerations - 1);
    expect_exact_replay(r, best_of(last), kGenerations - 1, out);
    EXPECT_EQ(r["chosen"], "best");
    EXPECT_EQ(r["descriptor"], name == "nm2-1" ? "nm2" : "nm0");

    // The run recorded the same individual's trajectory: the two are the same frames.
    const Trajectory mine = read_trajectory(out);
    char stored[32];
    std::snprintf(stored, sizeof stored, "gen-%05d.h5", kGenerations - 1);
    const Trajectory runs = read_trajectory(experiment() / "out" / "trajectories" / name / stored);
    EXPECT_EQ(runs.info.genome, mine.info.genome);
    ASSERT_EQ(runs.frames.size(), mine.frames.size());
    for (std::size_t f = 0; f < runs.frames.size(); ++f) {
      EXPECT_EQ(runs.frames[f].step, mine.frames[f].step);
      EXPECT_EQ(bits(runs.frames[f].position), bits(mine.frames[f].position)) << "frame " << f;
      EXPECT_EQ(bits(runs.frames[f].radius), bits(mine.frames[f].radius)) << "frame " << f;
      EXPECT_EQ(runs.frames[f].id, mine.frames[f].id);
    }
  }
}

TEST(Replay, BestOfGenerationZeroAndAChosenGenomeAreReproducedBitForBit) {
  const fs::path file = run_file("nm2-1");
  const fs::path best = experiment() / "replays" / "nm2-gen0-best.h5";
  expect_exact_replay(replay_json(file.string() + " --generation 0 --out " + best.string()),
                      best_of(stored_generation(file, 0)), 0, best);

  // Not the best: the last individual of generation 1, chosen by its id.
  const std::vector<Individual> population = stored_generation(file, 1);
  const Individual& chosen = population.back();
  const fs::path out = experiment() / "replays" / "nm2-gen1-chosen.h5";
  const nlohmann::json r =
      replay_json(file.string() + " --generation 1 --genome " +
                  std::to_string(value_of(chosen.id)) + " --out " + out.string());
  expect_exact_replay(r, chosen, 1, out);
  EXPECT_EQ(r["chosen"], "id");
}

TEST(Replay, TextReportSaysIdentical) {
  const fs::path out = experiment() / "replays" / "text.h5";
  const Outcome o =
      run(kBenthic + " replay " + run_file("survival-1").string() + " --out " + out.string());
  EXPECT_EQ(o.status, 0) << o.out;
  EXPECT_THAT(o.out, HasSubstr("the best: highest stored survival, the first on ties"));
  EXPECT_THAT(o.out, HasSubstr("result     identical"));
  EXPECT_THAT(o.out, HasSubstr("max cells"));
}

TEST(Replay, ATamperedStoredSurvivalIsReportedAsDifferent) {
  const fs::path copy = experiment() / "tampered.h5";
  fs::copy_file(run_file("survival-1"), copy, fs::copy_options::overwrite_existing);
  const std::vector<Individual> population = stored_generation(copy, kGenerations - 1);
  const auto best = std::max_element(population.begin(), population.end(),
                                     [](const Individual& a, const Individual& b) {
                                       return a.evaluation.survival < b.evaluation.survival;
                                     });
  std::uint64_t row = 0;
  {
    const RunFile file = RunFile::open(copy, h5::Access::read_only);
    row =
        file.statistics().back().first_row + static_cast<std::uint64_t>(best - population.begin());
  }
  {
    h5::File h5 = h5::File::open(copy, h5::Access::read_write);
    const double nudged = std::nextafter(best->evaluation.survival, 1e9);  // one ulp more
    h5.open_group("individuals").open_dataset("survival").write_rows(row, std::span(&nudged, 1));
    h5.close();
  }
  const fs::path out = experiment() / "replays" / "tampered-replay.h5";
  const Outcome o = run(kBenthic + " replay " + copy.string() + " --out " + out.string());
  EXPECT_EQ(o.status, 1) << o.out;
  EXPECT_THAT(o.out, HasSubstr("survival    replayed"));
  EXPECT_THAT(o.out, HasSubstr("DIFFERENT"));
  EXPECT_THAT(o.out, HasSubstr("differs from the run file's stored evaluation"));
}

TEST(Replay, ARunFileOfAnotherModelRevisionIsRefusedInsteadOfReportedAsDifferent) {
  const fs::path copy = experiment() / "revision-1.h5";
  fs::copy_file(run_file("survival-1"), copy, fs::copy_options::overwrite_existing);
  std::string program_version;
  {
    RunFile file = RunFile::open(copy, h5::Access::read_write);
    program_version = file.header().provenance.program_version;
    nlohmann::json job = nlohmann::json::parse(file.header().job_json);
    job.erase("model_revision");  // as benthic 0.1.0 wrote it
    file.replace_job(job.dump());
  }
  const fs::path out = experiment() / "replays" / "revision-1.h5";
  const Outcome o = run(kBenthic + " replay " + copy.string() + " --out " + out.string());
  EXPECT_EQ(o.status, 1) << o.out;
  EXPECT_THAT(o.out,
              HasSubstr("written by benthic " + program_version + " under model revision 1"));
  EXPECT_THAT(o.out, HasSubstr("replaying it would not reproduce its numbers"));
  EXPECT_THAT(o.out, ::testing::Not(HasSubstr("DIFFERENT")));
  EXPECT_FALSE(fs::exists(out));
}

TEST(Replay, MissingGenerationsGenomesAndForeignFilesGetClearErrors) {
  const fs::path out = experiment() / "replays" / "error.h5";
  const std::string file = run_file("nm2-1").string();
  Outcome o = run(kBenthic + " replay " + file + " --generation 9 --out " + out.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_THAT(o.out, HasSubstr("has no generation 9: it holds generations 0..2")) << o.out;

  const std::vector<Individual> population = stored_generation(run_file("nm2-1"), 2);
  std::uint64_t absent = 0;
  for (const Individual& ind : population) absent = std::max(absent, value_of(ind.id) + 100);
  o = run(kBenthic + " replay " + file + " --genome " + std::to_string(absent) + " --out " +
          out.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_THAT(o.out, HasSubstr("generation 2 has no genome " + std::to_string(absent) +
                               "; its genome ids are "))
      << o.out;
  EXPECT_THAT(o.out, HasSubstr(std::to_string(value_of(population.back().id)))) << o.out;

  o = run(kBenthic + " replay " + file + " --genome first --out " + out.string());
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.out, HasSubstr("neither `best` nor a genome id")) << o.out;

  const fs::path trajectory = experiment() / "out" / "trajectories" / "nm2-1" / "gen-00000.h5";
  o = run(kBenthic + " replay " + trajectory.string() + " --out " + out.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_THAT(o.out, HasSubstr("'benthic-trajectory' file where a 'benthic-run' was expected"))
      << o.out;

  const fs::path text = experiment() / "not-hdf5.h5";
  std::ofstream(text) << "not an HDF5 file";
  o = run(kBenthic + " replay " + text.string() + " --out " + out.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_THAT(o.out, HasSubstr(text.string())) << o.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Replay, PngDrawsOnePicturePerTime) {
  if (run("/usr/bin/python3 -c 'import matplotlib, h5py'").status != 0)
    GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib and h5py";
  const fs::path pictures = experiment() / "pictures";
  const fs::path out = experiment() / "replays" / "drawn.h5";
  const nlohmann::json r =
      replay_json(run_file("nm2-1").string() + " --generation 0 --genome 2 --out " + out.string() +
                  " --png " + pictures.string() + " --times 0,5,10 --colour state");
  const auto written = r["pictures"].get<std::vector<std::string>>();
  ASSERT_EQ(written.size(), 3u) << r.dump(2);
  for (const char* time : {"0000.000", "0005.000", "0010.000"}) {
    const fs::path png = pictures / ("drawn-t00" + std::string(time) + ".png");
    EXPECT_NE(std::find(written.begin(), written.end(), png.string()), written.end()) << png;
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 1000u) << png;
  }

  // The script on its own: its help, and the default times (the last frame with cells among
  // them: a dead organism's last frame is empty).
  EXPECT_EQ(run("/usr/bin/python3 " BENTHIC_SOURCE_DIR "/jobs/scripts/draw_organism.py --help").status, 0);
  const Outcome o =
      run("/usr/bin/python3 " BENTHIC_SOURCE_DIR "/jobs/scripts/draw_organism.py " + out.string() +
          " --out " + (pictures / "default").string() + " --colour light");
  EXPECT_EQ(o.status, 0) << o.out;
  const Trajectory t = read_trajectory(out);
  const auto living = std::find_if(t.frames.rbegin(), t.frames.rend(),
                                   [](const TrajectoryFrame& f) { return !f.radius.empty(); });
  ASSERT_NE(living, t.frames.rend());
  char last[32];
  std::snprintf(last, sizeof last, "drawn-t%010.3f.png", living->clock);
  EXPECT_TRUE(fs::exists(pictures / "default" / last)) << o.out;
  EXPECT_GT(std::distance(fs::directory_iterator(pictures / "default"), fs::directory_iterator{}),
            1);
}

}  // namespace
}  // namespace benthic
