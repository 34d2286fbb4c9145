// `benthic resume`: a job killed with SIGKILL at any instant and resumed writes exactly what an
// uninterrupted job writes (timings, host names and creation times aside); damaged files are
// reported and the previous checkpoint or the mirror is used; changed parameters are refused.
// Runs the built executable on a tiny job (2 runs of 6 genomes for 4 generations).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "engine/core/random.hpp"
#include "io/h5/checksum.hpp"
#include "io/h5/file.hpp"
#include "io/job/job_file.hpp"
#include "io/store/checkpoint.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "io/store_testing.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kJob = R"(preset = "paper"
[experiment]
name = "tiny"
conditions = ["nm0", "survival"]
runs_per_condition = 1
[evolution]
population = 6
generations = 4
[novelty]
k = 3
[world]
duration = 15.0
max_cells = 30
[output]
trajectory_every = 2
frame_interval = 50
checkpoints_kept = 2
)";

std::string binary() {
  return std::string(BENTHIC_BINARY_DIR) + "/jobs/benthic";
}

// The executable started with `args`, its output going to `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<std::string> all{binary()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!freopen(log.c_str(), "w", stdout) || !freopen(log.c_str(), "a", stderr)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

struct Outcome {
  int status = -1;  // the exit status, -1 when killed
  std::string output;
};

std::string text_of(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

Outcome finish(pid_t pid, const fs::path& log) {
  int status = 0;
  waitpid(pid, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text_of(log)};
}

Outcome run(const std::vector<std::string>& args, const fs::path& log) {
  return finish(spawn(args, log), log);
}

// Kills `pid` with SIGKILL once `ready()` holds and `delay` has passed after it. `killed` is false
// when the process ended by itself first; `status` is then its exit status.
struct Ending {
  bool killed = false;
  int status = -1;
};
Ending kill_when(pid_t pid, const std::function<bool()>& ready, std::chrono::milliseconds delay) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  auto ended = [&] { return waitpid(pid, &status, WNOHANG) == pid; };
  while (!ready()) {
    if (ended()) return {false, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  std::this_thread::sleep_for(delay);
  if (ended()) return {false, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return {true, -1};
}

bool has_checkpoint(const fs::path& dir) {
  for (const char* run : {"nm0-1", "survival-1"})
    if (!list_checkpoints(dir / "checkpoints" / run).empty()) return true;
  return false;
}

// What may differ between two runs of a job: timings, host, ranks, creation time, and a
// checkpoint's checksum (its content holds timings).
bool timing_or_provenance(const std::string& path) {
  for (const char* suffix : {"/seconds", "/evaluation_seconds", "/wall_seconds", "@host",
                             "@created", "@ranks", "@program_version", "/@checksum"})
    if (path.ends_with(suffix)) return true;
  return false;
}

// status.json without what depends on the clock or on the session (an interrupted job's resume
// counts only its own evaluations).
nlohmann::json without_timings(nlohmann::json status) {
  const auto strip = [](nlohmann::json& figures) {
    for (const char* key :
         {"evaluations", "evaluations_per_second", "elapsed_seconds", "seconds_left"})
      figures.erase(key);
  };
  status.erase("updated");
  strip(status["overall"]);
  for (nlohmann::json& run : status["runs"]) strip(run);
  return status;
}

// Every file of an experiment directory but the lock, relative to it.
std::set<std::string> files_of(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != ".benthic.lock")
      files.insert(fs::relative(entry.path(), dir).string());
  return files;
}

// The differences between two experiment directories, one line each ("" when none).
std::string differences(const fs::path& a, const fs::path& b) {
  std::string report;
  const std::set<std::string> files_a = files_of(a), files_b = files_of(b);
  if (files_a != files_b) {
    for (const std::string& f : files_a)
      if (!files_b.count(f)) report += "only in " + a.string() + ": " + f + "\n";
    for (const std::string& f : files_b)
      if (!files_a.count(f)) report += "only in " + b.string() + ": " + f + "\n";
  }
  for (const std::string& f : files_a) {
    if (!files_b.count(f)) continue;
    if (f.ends_with(".h5")) {
      const auto da =
          h5::content_digests(h5::File::open(a / f, h5::Access::read_only), timing_or_provenance);
      const auto db =
          h5::content_digests(h5::File::open(b / f, h5::Access::read_only), timing_or_provenance);
      for (const auto& [path, digest] : da)
        if (!db.count(path) || db.at(path) != digest) report += f + ": " + path + " differs\n";
      for (const auto& [path, digest] : db)
        if (!da.count(path)) report += f + ": " + path + " only in " + b.string() + "\n";
    } else if (f == "status.json") {
      const auto ja = without_timings(nlohmann::json::parse(text_of(a / f)));
      const auto jb = without_timings(nlohmann::json::parse(text_of(b / f)));
      if (ja != jb) report += f + " differs\n";
    } else if (f == "events.jsonl") {
      // Times, and a resumed job's own lines (stop, resume, generations done again).
    } else if (text_of(a / f) != text_of(b / f)) {
      report += f + " differs\n";
    }
  }
  return report;
}

// The uninterrupted job every test compares with, made once per build of the executable: ctest
// runs each test in its own process, so the reference lives in the build tree, keyed by the job
// and the executable it was made by.
fs::path make_reference(const fs::path& job) {
  const fs::path exe = binary();
  const auto stamp = fs::last_write_time(exe).time_since_epoch().count();
  const std::uint64_t key = hash_combine(
      hash_combine(mix64(std::hash<std::string>{}(kJob)), static_cast<std::uint64_t>(stamp)),
      fs::file_size(exe));
  const fs::path reference =
      fs::path(BENTHIC_BINARY_DIR) / "tests" / ("resume_reference_" + std::to_string(key));
  if (fs::exists(reference / "status.json")) return reference;
  for (const auto& old : fs::directory_iterator(reference.parent_path())) {  // of older builds
    const std::string name = old.path().filename().string();
    if (name.starts_with("resume_reference_") && name.find(".making") == std::string::npos)
      fs::remove_all(old.path());
  }
  const fs::path making = reference.string() + ".making." + std::to_string(getpid());
  fs::remove_all(making);
  const Outcome made =
      run({"run", job.string(), "--out", making.string()}, making.string() + ".log");
  EXPECT_EQ(made.status, 0) << made.output;
  fs::remove(making.string() + ".log");
  std::error_code taken;  // another process may have made it meanwhile: then keep theirs
  fs::rename(making, reference, taken);
  if (taken) fs::remove_all(making);
  return reference;
}

class Resume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new test::TempDirectory("Resume_job");
    std::ofstream(job()) << kJob;
    reference_ = make_reference(job());
  }
  static void TearDownTestSuite() {
    delete scratch_;
    scratch_ = nullptr;
  }
  static fs::path job() { return *scratch_ / "tiny.toml"; }
  static fs::path reference_dir() { return reference_; }
  fs::path dir() const { return here_.path() / "out"; }
  fs::path log(const std::string& name) const { return here_ / (name + ".log"); }
  // Starts `benthic run` and kills it with SIGKILL as soon as a checkpoint exists.
  bool run_killed_at_first_checkpoint() const {
    const pid_t pid = spawn({"run", job().string(), "--out", dir().string()}, log("run"));
    return kill_when(
               pid, [&] { return has_checkpoint(dir()); }, std::chrono::milliseconds(0))
        .killed;
  }
  Outcome resume(const std::vector<std::string>& extra = {}) const {
    std::vector<std::string> args{"resume", dir().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args, log("resume"));
  }

  static inline test::TempDirectory* scratch_ = nullptr;
  static inline fs::path reference_;
  test::TempDirectory here_;
};

TEST_F(Resume, KilledAtAnyInstantAndResumedWritesWhatAnUninterruptedJobWrites) {
  // First kill: as soon as a checkpoint exists.
  ASSERT_TRUE(run_killed_at_first_checkpoint()) << text_of(log("run"));
  // Then resumes killed at random instants, until one runs to the end.
  RandomStream rng(2024, Purpose::test);
  int kills = 1;
  std::optional<Outcome> completed;
  for (int attempt = 0; attempt < 3 && !completed; ++attempt) {
    const auto delay = std::chrono::milliseconds(20 + rng.below(400));
    const pid_t pid = spawn({"resume", dir().string()}, log("resume"));
    const Ending ending = kill_when(
        pid, [] { return true; }, delay);
    if (ending.killed)
      ++kills;
    else
      completed = Outcome{ending.status, text_of(log("resume"))};
  }
  if (!completed) completed = resume();
  ASSERT_EQ(completed->status, 0) << completed->output;
  EXPECT_THAT(completed->output,
              AllOf(HasSubstr("all 2 runs finished"), HasSubstr("benthic info")));
  EXPECT_GE(kills, 2);
  RecordProperty("kills", kills);
  EXPECT_EQ(differences(reference_dir(), dir()), "") << kills << " kills";
}

// The most dangerous instant: while a run file is being appended to (its marker file exists).
TEST_F(Resume, KilledWhileARunFileIsBeingWrittenAndResumedWritesTheSame) {
  auto writing = [&] {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir() / "runs", error))
      if (entry.path().extension() == ".writing") return true;
    return false;
  };
  int hits = 0;
  pid_t pid = spawn({"run", job().string(), "--out", dir().string()}, log("run"));
  for (int attempt = 0; attempt < 6 && hits < 2; ++attempt) {
    if (attempt > 0) pid = spawn({"resume", dir().string()}, log("resume"));
    if (!kill_when(pid, writing, std::chrono::milliseconds(0)).killed) break;
    hits += writing() ? 1 : 0;  // the marker outlived the process: killed inside the append
  }
  const Outcome last = resume();
  ASSERT_EQ(last.status, 0) << last.output;
  EXPECT_GE(hits, 1) << "no kill landed inside an append";
  RecordProperty("kills_inside_an_append", hits);
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

TEST_F(Resume, AJobStoppedBySigtermSaysHowToResumeAndResumesToTheSame) {
  const pid_t pid = spawn({"run", job().string(), "--out", dir().string()}, log("run"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!has_checkpoint(dir()) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGTERM);
  const Outcome stopped = finish(pid, log("run"));
  if (stopped.status == 0) GTEST_SKIP() << "the job finished before SIGTERM arrived";
  EXPECT_EQ(stopped.status, 1);
  EXPECT_THAT(stopped.output, AllOf(HasSubstr("stopped by signal 15"),
                                    HasSubstr("benthic resume " + dir().string())));
  const auto status = nlohmann::json::parse(text_of(dir() / "status.json"));
  EXPECT_EQ(status["state"], "stopped");
  const Outcome info = run({"info", dir().string()}, log("info"));
  EXPECT_THAT(info.output, HasSubstr("stopped"));
  const Outcome resumed = resume();
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(differences(reference_dir(), dir()), "");
  // events.jsonl: the start, the stop with its signal, then the resume and the finish.
  std::vector<nlohmann::json> events;
  std::istringstream lines(text_of(dir() / "events.jsonl"));
  for (std::string line; std::getline(lines, line);) events.push_back(nlohmann::json::parse(line));
  ASSERT_GE(events.size(), 4u);
  EXPECT_EQ(events.front()["event"], "start");
  const auto stop = std::find_if(events.begin(), events.end(),
                                 [](const nlohmann::json& e) { return e["event"] == "stop"; });
  ASSERT_NE(stop, events.end());
  EXPECT_EQ((*stop)["signal"], SIGTERM);
  ASSERT_NE(stop + 1, events.end());
  EXPECT_EQ((*(stop + 1))["event"], "resume");
  EXPECT_EQ(events.back()["event"], "finish");
}

// One evaluation of seconds (dt = 1e-5: a seed living 41.7 time units takes 4.2 M steps, 5 s
// here). A serial run checked the stop signals only between evaluations, so SIGTERM took effect
// when the evaluation ended; it now does at the next step, the evaluation being dropped and done
// again by resume, whose files are those of an uninterrupted job.
constexpr const char* kLongJob = R"(preset = "paper"
[experiment]
name = "long"
conditions = ["survival"]
runs_per_condition = 1
[evolution]
population = 4
generations = 1
[world]
dt = 1e-5
[output]
trajectory_every = 0
)";

TEST(Stop, SigtermStopsALongEvaluationWithinASecondAndResumeRedoesItToTheSame) {
  test::TempDirectory here;
  const fs::path job = here / "long.toml";
  std::ofstream(job) << kLongJob;
  const Outcome whole =
      run({"run", job.string(), "--out", (here / "whole").string()}, here / "whole.log");
  ASSERT_EQ(whole.status, 0) << whole.output;

  const fs::path dir = here / "stopped";
  const pid_t pid = spawn({"run", job.string(), "--out", dir.string()}, here / "run.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(dir / "status.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  // Inside the second evaluation (0.6 s to 4.7 s after set-up here).
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto signalled = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  const Outcome stopped = finish(pid, here / "run.log");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  RecordProperty("seconds_to_stop", std::to_string(seconds));
  EXPECT_LT(seconds, 1.0) << "SIGTERM took effect after " << seconds << " s";
  EXPECT_EQ(stopped.status, 1) << stopped.output;
  EXPECT_THAT(stopped.output, AllOf(HasSubstr("stopped by signal 15"),
                                    HasSubstr("benthic resume " + dir.string())));
  const Outcome resumed = run({"resume", dir.string()}, here / "resume.log");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(differences(here / "whole", dir), "");
}

// A second `run` into a directory a running job holds was told to use `benthic resume`.
TEST_F(Resume, RunIntoADirectoryAnotherProcessIsWritingSaysItIsInUse) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const DirectoryLock held(dir() / ".benthic.lock");
  const pid_t pid = spawn({"run", job().string(), "--out", dir().string()}, log("run"));
  const Outcome refused = finish(pid, log("run"));
  EXPECT_EQ(refused.status, 1);
  EXPECT_THAT(refused.output, AllOf(HasSubstr("in use"), Not(HasSubstr("benthic resume"))));
}

// runs/survival-1.h5 copied over runs/nm0-1.h5: info showed survival-1's numbers under nm0-1,
// compare counted survival-1 twice, resume said the experiment was finished, all with status 0.
TEST_F(Resume, ARunFileOfAnotherRunIsRefusedByInfoCompareAndResumeChangingNothing) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  fs::copy_file(dir() / "runs" / "survival-1.h5", dir() / "runs" / "nm0-1.h5",
                fs::copy_options::overwrite_existing);
  const fs::path before = here_ / "before";
  fs::copy(dir(), before, fs::copy_options::recursive);
  const std::string belongs = "runs/nm0-1.h5: belongs to run survival-1";
  for (const std::vector<std::string>& command :
       {std::vector<std::string>{"info", dir().string()},
        {"info", "--json", dir().string()},
        {"compare", dir().string()},
        {"replay", (dir() / "runs" / "nm0-1.h5").string(), "--out", (here_ / "x.h5").string()},
        {"resume", dir().string(), "--set", "evolution.generations=6"}}) {
    const Outcome o = run(command, log(command[0]));
    EXPECT_EQ(o.status, 1) << command[0] << ": " << o.output;
    EXPECT_THAT(o.output, HasSubstr(belongs)) << command[0];
  }
  EXPECT_EQ(differences(before, dir()), "");
}

// A finished run file without one dataset of individuals/ or archive/ passed info, compare and
// resume; only replay noticed, and `resume --set evolution.generations=N` extended the other
// runs, failing late. Every reader now checks every table: info and compare refuse the file,
// resume says so before changing anything and does that run again (as for any damaged file).
TEST_F(Resume, AMissingDatasetIsFoundByEveryReaderFirst) {
  for (const char* dataset : {"individuals/beta", "archive/genome"}) {
    fs::remove_all(dir());
    fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
    {
      const h5::File file = h5::File::open(dir() / "runs" / "nm0-1.h5", h5::Access::read_write);
      const std::string path(dataset);
      file.open_group(path.substr(0, path.find('/'))).remove(path.substr(path.find('/') + 1));
    }
    const std::string missing = "runs/nm0-1.h5: /" + std::string(dataset) + ": missing";
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"info", dir().string()}, {"compare", dir().string()}}) {
      const Outcome o = run(command, log(command[0]));
      EXPECT_EQ(o.status, 1) << dataset << ", " << command[0] << ": " << o.output;
      EXPECT_THAT(o.output, HasSubstr(missing)) << command[0];
    }
    const Outcome resumed = resume();
    EXPECT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_THAT(resumed.output,
                AllOf(HasSubstr("run nm0-1 starts over from generation 0"), HasSubstr(missing)));
    EXPECT_EQ(differences(reference_dir(), dir()), "") << dataset;
  }
}

// info exited 0 and called every run healthy with the newest checkpoint truncated, a byte
// flipped or a dataset deleted, although resume would fall back to an older one.
TEST_F(Resume, InfoChecksTheCheckpointsAndSaysWhichOneResumeWouldUse) {
  const fs::path newest = fs::path("checkpoints") / "nm0-1" / "gen-00004.ckpt.h5";
  const std::vector<std::function<void(const fs::path&)>> damages{
      [](const fs::path& f) { fs::resize_file(f, fs::file_size(f) / 2); },
      [](const fs::path& f) { test::flip_byte(f, fs::file_size(f) - 100); },
      [](const fs::path& f) {
        const h5::File file = h5::File::open(f, h5::Access::read_write);
        file.remove(file.members().front());
      }};
  for (std::size_t i = 0; i < damages.size(); ++i) {
    fs::remove_all(dir());
    fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
    const Outcome healthy = run({"info", dir().string()}, log("info"));
    EXPECT_EQ(healthy.status, 0) << healthy.output;
    EXPECT_THAT(healthy.output, HasSubstr("resume continues from " + (dir() / newest).string() +
                                          " (generation 4)"));
    damages[i](dir() / newest);
    const Outcome info = run({"info", dir().string()}, log("info"));
    EXPECT_EQ(info.status, 1) << i << ": " << info.output;
    EXPECT_THAT(
        info.output,
        AllOf(HasSubstr("DAMAGED checkpoint: checkpoint skipped: " + (dir() / newest).string()),
              HasSubstr("resume continues from " +
                        (dir() / "checkpoints" / "nm0-1" / "gen-00003.ckpt.h5").string())))
        << i;
    const Outcome json = run({"info", "--json", dir().string()}, log("json"));
    EXPECT_EQ(json.status, 1) << i;
    EXPECT_THAT(json.output, HasSubstr("\"checkpoint_problems\": [\n        \"checkpoint skipped"))
        << i;
  }
}

// A damaged trajectory (replay makes it again) or a damaged experiment.h5 attribute made resume
// refuse the whole experiment with no remedy. Both are derived from the run files: made again,
// and the directory ends as an uninterrupted job leaves it.
TEST_F(Resume, ADamagedTrajectoryOrExperimentFileIsMadeAgainFromTheRunFiles) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const fs::path trajectory = dir() / "trajectories" / "nm0-1" / "gen-00002.h5";
  fs::resize_file(trajectory, fs::file_size(trajectory) / 2);
  {
    const h5::File file = h5::File::open(dir() / "experiment.h5", h5::Access::read_write);
    ASSERT_GE(H5Adelete(file.id(), "generations"), 0);
  }
  const Outcome info = run({"info", dir().string()}, log("info"));
  EXPECT_EQ(info.status, 1);
  EXPECT_THAT(info.output, HasSubstr("`benthic resume " + dir().string() + "` makes it again"));
  const Outcome resumed = resume();
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_THAT(resumed.output,
              AllOf(HasSubstr((dir() / "experiment.h5").string() +
                              " was damaged (attribute 'generations' is missing"),
                    HasSubstr("made again from the run files"),
                    HasSubstr("trajectory " + trajectory.string() + " was damaged"),
                    HasSubstr("recorded again from " + (dir() / "runs" / "nm0-1.h5").string())));
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

// Under the farm a worker writes a champion's trajectory while the master goes on: a kill can
// leave a due trajectory missing behind a newer checkpoint. Resume records it again.
TEST_F(Resume, ATrajectoryThatWasDueAndIsMissingIsRecordedAgain) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const fs::path trajectory = dir() / "trajectories" / "nm0-1" / "gen-00002.h5";
  ASSERT_TRUE(fs::remove(trajectory));
  ASSERT_TRUE(fs::remove(xdmf_path(trajectory)));
  const Outcome resumed = resume();
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("trajectory " + trajectory.string() +
                                        " was due and missing; recorded again from"));
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

// A kill while a file was being replaced leaves its temporary (NAME.tmp) beside it.
TEST_F(Resume, TheTemporaryFilesAKillLeftBehindAreRemoved) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const std::vector<fs::path> leftovers{dir() / "experiment.h5.tmp", dir() / "status.json.tmp",
                                        dir() / "checkpoints" / "nm0-1" / "gen-00004.ckpt.h5.tmp",
                                        dir() / "trajectories" / "nm0-1" / "gen-00003.h5.tmp"};
  for (const fs::path& path : leftovers) std::ofstream(path) << "half";
  const Outcome resumed = resume();
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  for (const fs::path& path : leftovers) {
    EXPECT_FALSE(fs::exists(path)) << path;
    EXPECT_THAT(resumed.output, HasSubstr("removed " + path.string()));
  }
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

TEST_F(Resume, ExtendingAFinishedJobEqualsRunningItLongerFromTheStart) {
  const Outcome shorter =
      run({"run", job().string(), "--out", dir().string(), "--set", "evolution.generations=3"},
          log("run"));
  ASSERT_EQ(shorter.status, 0) << shorter.output;
  const Outcome extended = resume({"--set", "evolution.generations=4"});
  ASSERT_EQ(extended.status, 0) << extended.output;
  EXPECT_THAT(extended.output, HasSubstr("evolution.generations changes from 3 to 4"));
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

TEST_F(Resume, AFinishedJobWithNothingMoreToDoSaysSoAndSucceeds) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const Outcome again = resume();
  EXPECT_EQ(again.status, 0);
  EXPECT_THAT(again.output, AllOf(HasSubstr("is finished"), HasSubstr("evolution.generations")));
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

TEST_F(Resume, ACheckpointAKillLeftBehindThePruningIsRemovedOnResume) {
  // A kill between a new checkpoint's rename and the removal of the oldest leaves
  // checkpoints_kept + 1; at the last generation no later save prunes it: resume must.
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const fs::path checkpoints = dir() / "checkpoints" / "nm0-1";
  const auto kept = list_checkpoints(checkpoints);
  ASSERT_EQ(kept.size(), 2u);
  fs::copy_file(kept.front().path, checkpoints / "gen-00000.ckpt.h5");
  ASSERT_EQ(list_checkpoints(checkpoints).size(), 3u);
  const Outcome again = resume();
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

TEST_F(Resume, OtherParametersThanTheJobOrACheckpointWasMadeWithAreRefusedByName) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const Outcome changed = resume({"--set", "evolution.population=7"});
  EXPECT_EQ(changed.status, 1);
  EXPECT_THAT(changed.output, HasSubstr("evolution.population: 6 -> 7"));
  const Outcome fewer = resume({"--set", "evolution.generations=3"});
  EXPECT_EQ(fewer.status, 1);
  EXPECT_THAT(fewer.output, HasSubstr("may only grow"));

  // A checkpoint made with another job (here: another world seed) is refused, naming it.
  const fs::path newest = list_checkpoints(dir() / "checkpoints" / "nm0-1").back().path;
  Checkpoint checkpoint = read_checkpoint(newest);
  JobParams other = job_from_json(checkpoint.job_json);
  other.world.simulation.seed += 1;
  checkpoint.job_json = job_to_json(other);
  write_checkpoint(newest, checkpoint.content());
  const Outcome refused = resume();
  EXPECT_EQ(refused.status, 1);
  EXPECT_THAT(refused.output,
              AllOf(HasSubstr(newest.filename().string()), HasSubstr("world.seed: 1001 -> 1000")));
}

TEST_F(Resume, AnExperimentOfAnotherModelRevisionIsRefusedNamingTheVersionThatMadeIt) {
  // An experiment written before model revisions existed (benthic 0.1.0) stores a job without
  // `model_revision`: revision 1, whose rules this program no longer computes.
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const fs::path file = dir() / "experiment.h5";
  ExperimentRecord record = read_experiment_file(file);
  nlohmann::json job = nlohmann::json::parse(record.job_json);
  job.erase("model_revision");
  record.job_json = job.dump();
  record.provenance.program_version = "0.1.0";
  write_experiment_file(file, record);
  const Outcome refused = resume();
  EXPECT_EQ(refused.status, 1);
  EXPECT_THAT(refused.output,
              AllOf(HasSubstr("written by benthic 0.1.0 under model revision 1"),
                    HasSubstr("computes model revision " + std::to_string(kModelRevision)),
                    HasSubstr("resuming it would not reproduce its numbers")));
}

TEST_F(Resume, ADamagedNewestCheckpointIsReportedAndThePreviousOneUsed) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const fs::path newest = list_checkpoints(dir() / "checkpoints" / "nm0-1").back().path;
  test::truncate_file(newest, fs::file_size(newest) / 2);
  // Make the run unfinished again in the experiment's eyes: resume must redo its last generation.
  const Outcome resumed = resume();
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_THAT(resumed.output,
              AllOf(HasSubstr("checkpoint skipped"), HasSubstr(newest.filename().string()),
                    HasSubstr("damaged"), HasSubstr("run nm0-1 continues at generation 3")));
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

TEST_F(Resume, ARunFileDamagedByAKillIsRestoredFromItsMirror) {
  ASSERT_TRUE(run_killed_at_first_checkpoint()) << text_of(log("run"));
  const fs::path run_file = dir() / "runs" / "nm0-1.h5";
  test::truncate_file(run_file, fs::file_size(run_file) / 2);
  const Outcome resumed = resume();
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_THAT(resumed.output, AllOf(HasSubstr("restored from its mirror"), HasSubstr("nm0-1.h5")));
  EXPECT_EQ(differences(reference_dir(), dir()), "");
}

TEST_F(Resume, RunRefusesADirectoryHoldingAnExperimentUnlessForced) {
  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const Outcome refused = run({"run", job().string(), "--out", dir().string()}, log("run"));
  EXPECT_EQ(refused.status, 1);
  EXPECT_THAT(refused.output,
              AllOf(HasSubstr("already holds an experiment"),
                    HasSubstr("benthic resume " + dir().string()), HasSubstr("--force")));
  const Outcome forced = run({"run", job().string(), "--out", dir().string(), "--force", "--set",
                              "evolution.generations=1"},
                             log("run"));
  ASSERT_EQ(forced.status, 0) << forced.output;
  EXPECT_FALSE(fs::exists(dir() / "checkpoints" / "nm0-1" / "gen-00004.ckpt.h5"));
}

TEST_F(Resume, InfoSummarisesAnExperimentAndNamesWhatIsWrongWithAFile) {
  const Outcome info = run({"info", reference_dir().string()}, log("info"));
  EXPECT_EQ(info.status, 0) << info.output;
  EXPECT_THAT(info.output,
              AllOf(HasSubstr("experiment tiny"), HasSubstr("nm0-1"), HasSubstr("survival-1"),
                    HasSubstr("finished"), HasSubstr("4/4"), HasSubstr("runs finished: 2 of 2")));
  const Outcome json = run({"info", reference_dir().string(), "--json"}, log("json"));
  const auto parsed = nlohmann::json::parse(json.output);
  EXPECT_EQ(parsed["runs"].size(), 2u);
  EXPECT_EQ(parsed["runs"][0]["generations_done"], 4);
  EXPECT_EQ(parsed["runs"][1]["archive_size"], 0);  // the survival condition archives nothing

  fs::copy(reference_dir(), dir(), fs::copy_options::recursive);
  const fs::path run_file = dir() / "runs" / "nm0-1.h5";
  test::truncate_file(run_file, fs::file_size(run_file) / 3);
  const Outcome damaged = run({"info", dir().string()}, log("damaged"));
  EXPECT_EQ(damaged.status, 1);
  EXPECT_THAT(damaged.output, AllOf(HasSubstr("DAMAGED"), HasSubstr(run_file.string())));
  const Outcome damaged_file = run({"info", run_file.string()}, log("damaged_file"));
  EXPECT_EQ(damaged_file.status, 1);
  EXPECT_THAT(damaged_file.output, AllOf(HasSubstr(run_file.string()), HasSubstr("damaged")));

  std::ofstream(here_ / "notes.h5") << "text";
  const Outcome text = run({"info", (here_ / "notes.h5").string()}, log("text"));
  EXPECT_EQ(text.status, 1);
  EXPECT_THAT(text.output, HasSubstr("notes.h5: not an HDF5 file"));
  h5::File::create(here_ / "foreign.h5").close();
  const Outcome foreign = run({"info", (here_ / "foreign.h5").string()}, log("foreign"));
  EXPECT_EQ(foreign.status, 1);
  EXPECT_THAT(foreign.output, HasSubstr("not one of benthic's"));
  // An experiment file under another name: info reads its directory's experiment.h5, so it used
  // to say that experiment.h5 was missing, and that resume would make it again.
  fs::copy_file(reference_dir() / "experiment.h5", here_ / "saved.h5");
  const Outcome renamed = run({"info", (here_ / "saved.h5").string()}, log("renamed"));
  EXPECT_EQ(renamed.status, 1);
  EXPECT_THAT(renamed.output, AllOf(HasSubstr("saved.h5: an experiment file, named otherwise than "
                                              "experiment.h5"),
                                    Not(HasSubstr("resume"))));
}

}  // namespace
}  // namespace benthic
