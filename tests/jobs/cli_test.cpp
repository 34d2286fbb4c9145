#include "jobs/cli/commands.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/job/job_file.hpp"
#include "io/job/job_reference.hpp"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

struct Outcome {
  int status;
  std::string out;
  std::string err;
};

// The command line run in this process, its console captured.
Outcome run(const std::vector<std::string>& arguments) {
  std::ostringstream out, err;
  std::vector<std::string> args{"benthic"};
  args.insert(args.end(), arguments.begin(), arguments.end());
  const int status = run_commands(args, Console{out, err});
  return {status, out.str(), err.str()};
}

// The built executable, its stdout and stderr together.
Outcome run_binary(const std::string& arguments) {
  const std::string binary = std::string(BENTHIC_BINARY_DIR) + "/jobs/benthic";
  if (!std::filesystem::exists(binary)) {
    ADD_FAILURE() << binary << " is not built (cmake --build ... --target benthic)";
    return {-1, "", ""};
  }
  FILE* pipe = popen((binary + " " + arguments + " 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output, ""};
}

std::string shipped(const std::string& name) {
  return std::string(BENTHIC_SOURCE_DIR) + "/jobs/" + name;
}

// A job file of the test's own, removed at the end.
class TempJob {
 public:
  explicit TempJob(const std::string& toml)
      : path_(std::filesystem::temp_directory_path() /
              ("benthic_cli_test_" + std::to_string(getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".toml")) {
    std::ofstream(path_) << toml;
  }
  ~TempJob() { std::filesystem::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

TEST(Cli, HelpExplainsTheProgramAndListsEverySubcommand) {
  const Outcome help = run({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, AllOf(HasSubstr("multicellular organisms"), HasSubstr("Subcommands:"),
                              HasSubstr("validate"), HasSubstr("job "), HasSubstr("reference"),
                              HasSubstr("Exit status")));
}

TEST(Cli, EverySubcommandHelpExplainsItsOptions) {
  const Outcome validate = run({"validate", "--help"});
  EXPECT_EQ(validate.status, 0);
  EXPECT_THAT(validate.out, AllOf(HasSubstr("JOB"), HasSubstr("--set SECTION.KEY=VALUE"),
                                  HasSubstr("runs_per_condition")));
  const Outcome job = run({"job", "--help"});
  EXPECT_EQ(job.status, 0);
  EXPECT_THAT(job.out, AllOf(HasSubstr("--json"), HasSubstr("--set"), HasSubstr("origin")));
  const Outcome reference = run({"reference", "--help"});
  EXPECT_EQ(reference.status, 0);
  EXPECT_THAT(reference.out, AllOf(HasSubstr("--markdown"), HasSubstr("--update")));
}

TEST(Cli, VersionPrintsTheProjectVersion) {
  const Outcome version = run({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, std::string("benthic ") + BENTHIC_VERSION + "\n");
}

TEST(Cli, MissingOrUnknownSubcommandOrOptionIsAUsageError) {
  const Outcome none = run({});
  EXPECT_EQ(none.status, exit_usage);
  EXPECT_THAT(none.err, AllOf(HasSubstr("a subcommand is required"), HasSubstr("Subcommands:")));
  const Outcome unknown_command = run({"frobnicate"});
  EXPECT_EQ(unknown_command.status, exit_usage);
  EXPECT_THAT(unknown_command.err, HasSubstr("frobnicate"));
  EXPECT_EQ(run({"validate"}).status, exit_usage);  // JOB is required
  const Outcome unknown = run({"validate", shipped("quickstart.toml"), "--sett", "a=1"});
  EXPECT_EQ(unknown.status, exit_usage);
  EXPECT_THAT(unknown.err, HasSubstr("--sett"));
}

// A negative --generation was taken as "the last one"; CLI::NonNegativeNumber printed its
// bound, DBL_MAX, with 309 digits.
TEST(Cli, OptionRangeErrorsSayTheRangeInWordsAndTheValueAsGiven) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"compare", "results/x", "--generation", "-5"},
        {"replay", "x.h5", "--out", "y.h5", "--generation", "1e400"},
        {"replay", "x.h5", "--out", "y.h5", "--times", "1,-2"}}) {
    const Outcome o = run(args);
    EXPECT_EQ(o.status, exit_usage) << args[0];
    EXPECT_THAT(o.err, HasSubstr("must be a number >= 0, got ")) << args[0];
    EXPECT_LT(o.err.size(), 200u) << o.err;
  }
}

TEST(Cli, VerboseIsAcceptedBeforeOrAfterTheSubcommand) {
  EXPECT_EQ(run({"--verbose", "validate", shipped("quickstart.toml")}).status, 0);
  EXPECT_EQ(run({"validate", shipped("quickstart.toml"), "--verbose"}).status, 0);
}

TEST(Cli, ValidateCountsTheRunsOfEveryShippedJob) {
  for (const auto& [name, runs] : std::vector<std::pair<std::string, std::string>>{
           {"paper.toml", "40 runs: 4 conditions \u00d7 10 runs_per_condition"},
           {"original-2016.toml", "40 runs: 4 conditions \u00d7 10 runs_per_condition"},
           {"quickstart.toml", "4 runs: 2 conditions \u00d7 2 runs_per_condition"},
           {"escape.toml", "2 runs: 2 conditions \u00d7 1 runs_per_condition"}}) {
    const Outcome validate = run({"validate", shipped(name)});
    EXPECT_EQ(validate.status, 0) << validate.err;
    EXPECT_EQ(validate.out, shipped(name) + ": valid (" + runs + ")\n");
    EXPECT_EQ(validate.err, "");
  }
}

TEST(Cli, ValidateAppliesSetOverrides) {
  const Outcome validate =
      run({"validate", shipped("quickstart.toml"), "--set", "experiment.runs_per_condition=3",
           "--set=experiment.conditions=[nm1]"});
  EXPECT_EQ(validate.status, 0) << validate.err;
  EXPECT_THAT(validate.out, HasSubstr("valid (3 runs: 1 condition \u00d7 3 runs_per_condition)"));
}

TEST(Cli, ValidatePrintsEveryErrorAndFails) {
  const TempJob job("[evolution]\npopulaton = 50\n[world]\nmax_cells = 0\n");
  const Outcome validate = run({"validate", job.path(), "--set", "novelty.k=x"});
  EXPECT_EQ(validate.status, exit_failure);
  EXPECT_EQ(validate.out, "");
  EXPECT_THAT(validate.err,
              AllOf(HasSubstr(job.path() + ": 3 errors"),
                    HasSubstr(job.path() + ":2: evolution.populaton: unknown key; did you mean "
                                           "`evolution.population`?"),
                    HasSubstr(job.path() + ":4: world.max_cells: must be in [1, 10000000], got 0"),
                    HasSubstr("command line: novelty.k: expected an integer")));
}

TEST(Cli, ValidateOfAMissingFileFails) {
  const Outcome validate = run({"validate", "/nonexistent/job.toml"});
  EXPECT_EQ(validate.status, exit_failure);
  EXPECT_THAT(validate.err, HasSubstr("cannot read the job file"));
}

TEST(Cli, JobPrintsTheResolvedJobAsTomlThatReadsBackTheSame) {
  const Outcome job = run({"job", shipped("quickstart.toml"), "--set", "evolution.population=30"});
  EXPECT_EQ(job.status, 0) << job.err;
  EXPECT_THAT(job.out, AllOf(HasSubstr("preset = \"paper\"  # file"), HasSubstr("[guards]"),
                             HasSubstr("# command line"), HasSubstr("duration         = 100.0")));
  const ResolvedJob expected = load_job(shipped("quickstart.toml"), {"evolution.population=30"});
  EXPECT_EQ(job_to_json(parse_job(job.out, "printed.toml").params), job_to_json(expected.params));
}

TEST(Cli, JobJsonGivesValuesAndOrigins) {
  const Outcome job =
      run({"job", shipped("quickstart.toml"), "--json", "--set", "evolution.population=30"});
  EXPECT_EQ(job.status, 0) << job.err;
  const auto json = nlohmann::json::parse(job.out);
  EXPECT_EQ(json["job"]["evolution"]["population"], 30);
  EXPECT_EQ(json["job"]["evolution"]["generations"], 8);
  EXPECT_EQ(json["origins"]["evolution"]["population"], "command line");
  EXPECT_EQ(json["origins"]["evolution"]["generations"], "file");
  EXPECT_EQ(json["origins"]["evolution"]["tournament"], "preset");
}

TEST(Cli, JobOfAnInvalidJobPrintsNothingOnStdoutAndFails) {
  const TempJob job("[world]\ndt = \"small\"\n");
  const Outcome printed = run({"job", job.path()});
  EXPECT_EQ(printed.status, exit_failure);
  EXPECT_EQ(printed.out, "");
  EXPECT_THAT(printed.err, HasSubstr("world.dt: expected a float"));
}

TEST(Cli, ReferencePrintsEveryKey) {
  const Outcome text = run({"reference"});
  const Outcome markdown = run({"reference", "--markdown"});
  EXPECT_EQ(text.status, 0);
  EXPECT_EQ(markdown.out, reference_markdown());
  for (const auto& key : key_reference()) {
    EXPECT_THAT(text.out, HasSubstr("  " + key.key + ": " + key.type));
    EXPECT_THAT(markdown.out, HasSubstr("| `" + key.key + "` | "));
  }
}

TEST(Cli, ReferenceUpdateRewritesTheGeneratedPartOfAFile) {
  const TempJob document("# intro\n" + std::string(reference_begin_marker) + "\nstale\n" +
                         std::string(reference_end_marker) + "\n");
  const Outcome update = run({"reference", "--update", document.path()});
  EXPECT_EQ(update.status, 0) << update.err;
  std::ifstream in(document.path());
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "# intro\n" + reference_markdown());
  EXPECT_THAT(text.str(), Not(HasSubstr("stale")));
}

TEST(CliBinary, ExitStatusesAndOutput) {
  const Outcome help = run_binary("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("Subcommands:"));
  const Outcome valid = run_binary("validate " + shipped("paper.toml"));
  EXPECT_EQ(valid.status, 0);
  EXPECT_THAT(valid.out, HasSubstr("paper.toml: valid (40 runs"));
  const TempJob bad("[evolution]\npopulation = \"many\"\n");
  const Outcome invalid = run_binary("validate " + bad.path());
  EXPECT_EQ(invalid.status, 1);
  EXPECT_THAT(invalid.out, HasSubstr("benthic: " + bad.path() + ": 1 error"));
  const Outcome job = run_binary("job " + shipped("quickstart.toml") + " --set world.seed=7");
  EXPECT_EQ(job.status, 0);
  EXPECT_THAT(job.out, HasSubstr("seed             = 7"));
  EXPECT_EQ(run_binary("").status, 2);
}

}  // namespace
}  // namespace benthic
