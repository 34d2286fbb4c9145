#include "io/job/job_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "io/job/job_param_walk.hpp"
#include "io/job/job_reference.hpp"
#include "io/job/key_suggest.hpp"
#include "io/job/toml_guard.hpp"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Every field as exact text (hexadecimal floats), independent of the writer under test, so that
// two JobParams compare equal only when every bit of every field is.
std::string exact(double x) {
  char text[64];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}
std::string exact(int x) {
  return std::to_string(x);
}
std::string exact(std::int64_t x) {
  return std::to_string(x);
}
std::string exact(bool x) {
  return x ? "true" : "false";
}
std::string exact(const std::string& x) {
  return "\"" + x + "\"";
}
std::string exact(const Vec3& x) {
  return exact(x.x()) + "," + exact(x.y()) + "," + exact(x.z());
}
template <class E>
requires std::is_enum_v<E> std::string exact(E x) {
  return "enum " + std::to_string(static_cast<int>(x));
}
template <class T>
std::string exact(const std::vector<T>& xs) {
  std::string text = "[";
  for (const auto& x : xs) text += exact(x) + ";";
  return text + "]";
}

std::vector<std::string> fingerprint(JobParams params) {
  std::vector<std::string> fields{"preset=" + exact(params.preset)};
  for_each_param(params, [&](const std::string& section, const ParamInfo& info, auto& field) {
    fields.push_back(section + "." + std::string(info.key) + "=" + exact(field));
  });
  return fields;
}

// The issues parse_job reports for a job that must be invalid.
std::vector<JobIssue> issues_of(const std::string& toml, const std::vector<std::string>& set = {}) {
  try {
    parse_job(toml, "job.toml", set);
  } catch (const JobFileError& e) {
    return e.issues();
  }
  ADD_FAILURE() << "the job was accepted:\n" << toml;
  return {};
}

std::string only_reason(const std::string& toml, const std::vector<std::string>& set = {}) {
  const auto issues = issues_of(toml, set);
  EXPECT_EQ(issues.size(), 1u);
  return issues.empty() ? "" : issues.front().reason;
}

std::string source_path(const std::string& relative) {
  return std::string(BENTHIC_SOURCE_DIR) + "/" + relative;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(KeySuggest, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("population", "populaton"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
}

TEST(KeySuggest, ClosestNameOnlyForPlausibleTypos) {
  const std::vector<std::string> sections{"world", "evolution", "novelty"};
  EXPECT_EQ(closest_name("evolutoin", sections), "evolution");
  EXPECT_EQ(closest_name("wrld", sections), "world");
  EXPECT_EQ(closest_name("genetics", sections), std::nullopt);
}

TEST(JobFile, EmptyFileIsThePaperPresetWithEveryOriginPreset) {
  const ResolvedJob job = parse_job("", "empty.toml");
  EXPECT_EQ(fingerprint(job.params), fingerprint(job_params(Preset::paper)));
  EXPECT_EQ(job.origins.size(), job_keys().size());
  for (const auto& key : job_keys()) EXPECT_EQ(job.origins.at(key), Origin::preset) << key;
}

TEST(JobFile, PresetKeySelectsTheOriginal2016Defaults) {
  const ResolvedJob job = parse_job("preset = \"original-2016\"\n", "job.toml");
  EXPECT_EQ(fingerprint(job.params), fingerprint(job_params(Preset::original_2016)));
  EXPECT_EQ(job.origins.at("preset"), Origin::file);
  EXPECT_EQ(job.origins.at("nutrient.sources"), Origin::preset);
}

TEST(JobFile, CommandLineBeatsFileWhichBeatsPreset) {
  const ResolvedJob job = parse_job("[evolution]\npopulation = 100\ngenerations = 50\n", "job.toml",
                                    {"evolution.population=50"});
  EXPECT_EQ(job.params.evo.evolution.population, 50);
  EXPECT_EQ(job.params.evo.evolution.generations, 50);
  EXPECT_EQ(job.params.evo.evolution.tournament, 3);
  EXPECT_EQ(job.origins.at("evolution.population"), Origin::command_line);
  EXPECT_EQ(job.origins.at("evolution.generations"), Origin::file);
  EXPECT_EQ(job.origins.at("evolution.tournament"), Origin::preset);
}

TEST(JobFile, CommandLinePresetReplacesTheDefaultsButNotTheFileValues) {
  const ResolvedJob job = parse_job("preset = \"paper\"\n[nutrient]\nsources = 190\n", "job.toml",
                                    {"preset=original-2016"});
  EXPECT_EQ(job.params.preset, Preset::original_2016);
  EXPECT_EQ(job.origins.at("preset"), Origin::command_line);
  EXPECT_EQ(job.params.world.nutrient.sources, 190);
  EXPECT_EQ(job.params.world.nutrient.quantity,
            job_params(Preset::original_2016).world.nutrient.quantity);
}

TEST(JobFile, SetValuesAreTomlWithBareStringsForTextFields) {
  const ResolvedJob job =
      parse_job("", "job.toml",
                {"world.seed_position=[0,-70,0]", "experiment.conditions=[\"survival\"]",
                 "mechanics.radius_damping_mode=spring-to-base", "experiment.name=2024",
                 "world.duration = 100"});
  EXPECT_EQ(job.params.world.simulation.seed_position, Vec3(0, -70, 0));
  EXPECT_THAT(job.params.experiment.conditions, ElementsAre("survival"));
  EXPECT_EQ(job.params.world.mechanics.radius_damping_mode, RadiusDamping::spring_to_base);
  EXPECT_EQ(job.params.experiment.name, "2024");
  EXPECT_EQ(job.params.world.simulation.duration, 100.0);
}

TEST(JobFile, SetAcceptsAListOfBareWordsWhoseQuotesTheShellRemoved) {
  const ResolvedJob job = parse_job("", "job.toml", {"experiment.conditions=[survival, nm0]"});
  EXPECT_THAT(job.params.experiment.conditions, ElementsAre("survival", "nm0"));
}

TEST(JobFile, TheLastSetOfAKeyWins) {
  const ResolvedJob job =
      parse_job("", "job.toml", {"evolution.population=30", "evolution.population=40"});
  EXPECT_EQ(job.params.evo.evolution.population, 40);
}

TEST(JobFile, IntegerIsAcceptedForAFloatKey) {
  EXPECT_EQ(parse_job("[world]\nduration = 100\n", "job.toml").params.world.simulation.duration,
            100.0);
}

TEST(JobFileErrors, UnknownKeySuggestsTheClosestKeyWithItsLine) {
  const auto issues = issues_of("[evolution]\npopulation = 100\npopulaton = 50\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 3);
  EXPECT_EQ(issues[0].key, "evolution.populaton");
  EXPECT_EQ(issues[0].message(),
            "job.toml:3: evolution.populaton: unknown key; did you mean `evolution.population`?");
}

TEST(JobFileErrors, KeyInTheWrongSectionSuggestsTheSectionThatHasIt) {
  EXPECT_THAT(only_reason("[world]\npopulation = 50\n"), HasSubstr("`evolution.population`"));
  EXPECT_THAT(only_reason("population = 50\n"),
              AllOf(HasSubstr("belong in a section"), HasSubstr("`evolution.population`")));
}

TEST(JobFileErrors, UnknownKeyFarFromAnyListsTheKeysOfItsSection) {
  EXPECT_THAT(only_reason("[novelty]\ncompletely_unrelated = 1\n"),
              HasSubstr("valid keys in [novelty]: k, self_neighbour, nm0_threshold"));
}

TEST(JobFileErrors, UnknownSectionIsReportedOnceAtItsHeaderWithASuggestion) {
  const auto issues =
      issues_of("[world]\ndt = 0.01\n[evolutoin]\npopulation = 50\ngenerations = 3\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 3);
  EXPECT_EQ(issues[0].key, "evolutoin");
  EXPECT_THAT(issues[0].reason, HasSubstr("unknown section; did you mean [evolution]?"));
}

TEST(JobFileErrors, WrongTypesNameTheExpectedAndTheGivenType) {
  EXPECT_EQ(only_reason("[world]\nduration = \"long\"\n"),
            "expected a float, got the string \"long\"");
  EXPECT_EQ(only_reason("[evolution]\npopulation = 2.5\n"),
            "expected an integer, got the float 2.5");
  EXPECT_EQ(only_reason("[evolution]\npopulation = 200.0\n"),
            "expected an integer, got the float 200.0");
  EXPECT_THAT(only_reason("[grn]\nbias_input = 1\n"), HasSubstr("expected a boolean"));
  EXPECT_THAT(only_reason("[experiment]\nname = [1]\n"), HasSubstr("expected a string"));
  EXPECT_EQ(only_reason("[[world]]\ndt = 0.01\n"),
            "expected a table [world], got an array of 1 elements");
  EXPECT_THAT(only_reason("[world]\nseed_position = \"up\"\n"),
              HasSubstr("expected array of 3 floats"));
}

TEST(JobFileErrors, ValueOutOfRangeNamesTheRange) {
  EXPECT_EQ(only_reason("[mechanics]\ncollision_factor = 5000\n"),
            "must be in [0, 1000], got 5000");
  EXPECT_EQ(only_reason("[evolution]\npopulation = 1\n"), "must be in [2, 1000000], got 1");
  EXPECT_EQ(only_reason("[descriptors]\nsnapshot_times = [10, 20, 50, 75, -1]\n"),
            "element 5: must be in [0, 1e7], got -1");
}

TEST(JobFileErrors, ListOfTheWrongLengthNamesTheLength) {
  EXPECT_EQ(only_reason("[world]\nseed_position = [0, 1]\n"), "expected 3 elements, got 2");
  EXPECT_EQ(only_reason("[morphogen]\nspreading = [1.0, 2.0, 3.0, 4.0]\n"),
            "expected 3 elements, got 4");
}

TEST(JobFileErrors, UnknownEnumValueListsTheValidOnes) {
  EXPECT_EQ(only_reason("[mechanics]\nradius_damping_mode = \"springy\"\n"),
            "unknown value \"springy\"; valid values: damping, spring-to-base");
}

TEST(JobFileErrors, UnknownPresetListsThePresets) {
  const auto issues = issues_of("preset = \"paper-2017\"\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "preset");
  EXPECT_EQ(issues[0].reason, "unknown value \"paper-2017\"; valid values: paper, original-2016");
}

TEST(JobFileErrors, CrossFieldChecksAreReportedAsJobParamsWordsThem) {
  JobParams expected = job_params(Preset::paper);
  expected.evo.evolution.delete_weight = 0.5;
  expected.evo.evolution.tournament = 50;
  expected.evo.evolution.population = 10;
  const auto messages = expected.validate();
  ASSERT_EQ(messages.size(), 3u);  // weights, tournament, novelty.k

  const auto issues =
      issues_of("[evolution]\ndelete_weight = 0.5\ntournament = 50\npopulation = 10\n");
  ASSERT_EQ(issues.size(), messages.size());
  for (std::size_t i = 0; i < messages.size(); ++i) {
    EXPECT_EQ(issues[i].reason, messages[i]);
    EXPECT_EQ(issues[i].source, "job.toml");
  }
}

TEST(JobFileErrors, EveryErrorIsReportedAtOnceInFileOrderThenCommandLineThenCrossField) {
  const std::string toml =
      "preset = \"paper\"\n"                // 1
      "[world]\n"                           // 2
      "seed_position = [0.0, 10.0, 0.0]\n"  // 3: valid alone, fails the cross-field check
      "max_cells = 0\n"                     // 4: out of range
      "[evolution]\n"                       // 5
      "generations = \"many\"\n"            // 6: wrong type
      "populaton = 20\n"                    // 7: unknown key
      "[mechanics]\n"                       // 8
      "radius_damping_mode = \"none\"\n";   // 9: bad enum
  const auto issues = issues_of(toml, {"novelty.kk=3"});
  ASSERT_EQ(issues.size(), 6u);
  std::vector<int> lines;
  for (const auto& issue : issues) lines.push_back(issue.line);
  EXPECT_THAT(lines, ElementsAre(4, 6, 7, 9, 0, 0));
  EXPECT_EQ(issues[4].source, "command line");
  EXPECT_THAT(issues[4].reason, HasSubstr("`novelty.k`"));
  EXPECT_THAT(issues[5].reason, HasSubstr("world.seed_position must be in the ground"));

  try {
    parse_job(toml, "job.toml", {"novelty.kk=3"});
  } catch (const JobFileError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("job.toml: 6 errors"));
    for (const auto& issue : issues) EXPECT_THAT(what, HasSubstr(issue.message()));
  }
}

TEST(JobFileErrors, TomlSyntaxErrorGivesToml11sMessageAndLine) {
  const auto issues = issues_of("[world]\nduration = = 3\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 2);
  EXPECT_THAT(issues[0].reason, AllOf(HasSubstr("TOML syntax error"), HasSubstr("duration = = 3")));
}

TEST(JobFileErrors, MalformedOrUnknownSetIsACommandLineError) {
  const auto issues = issues_of("", {"evolution.population", "evolutoin.population=3"});
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].source, "command line");
  EXPECT_THAT(issues[0].reason, HasSubstr("expected section.key=value"));
  EXPECT_THAT(issues[1].reason, HasSubstr("did you mean [evolution]?"));
  EXPECT_THAT(only_reason("", {"evolution.population=many"}),
              HasSubstr("expected an integer, got the string \"many\""));
}

TEST(JobFileErrors, MissingFileIsAnError) {
  try {
    load_job("/nonexistent/job.toml");
    FAIL() << "a missing file was accepted";
  } catch (const JobFileError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_THAT(e.issues()[0].reason, HasSubstr("cannot read the job file"));
  }
}

std::string repeated(const std::string& piece, int times) {
  std::string text;
  for (int i = 0; i < times; ++i) text += piece;
  return text;
}

// The TOML parser recurses per level: these used to end in SIGSEGV (arrays, 20,000 deep) or take
// more than 10 s (inline tables, 5,000 deep). Refused before parsing, naming the line.
TEST(JobFileErrors, NestingDeeperThanTheLimitIsRefusedBeforeParsingWithItsLine) {
  const std::string limit = std::to_string(kMaxTomlNesting);
  const std::vector<std::pair<std::string, int>> deep{
      {"\n[world]\nseed_position = " + repeated("[", 20000) + repeated("]", 20000) + "\n", 3},
      {"\n[experiment]\nname = " + repeated("{a=", 5000) + "1" + repeated("}", 5000) + "\n", 3},
      {"\n[experiment]\n" + repeated("a.", 20000) + "a = 1\n", 3},
      {"\n[" + repeated("a.", 20000) + "a]\n", 2},
      // Lines 2 and 3 open levels 2 and 3: level 65 is opened on line 65.
      {"\nx = [\n" + repeated("[\n", 100) + repeated("]\n", 100) + "]\n", 65},
      // [[...]] puts its keys 42 deep; 23 more dots reach 65.
      {"\n[[" + repeated("a.", 40) + "a]]\n" + repeated("b.", 30) + "b = 1\n", 3}};
  for (const auto& [toml, line] : deep) {
    const auto issues = issues_of(toml);
    ASSERT_EQ(issues.size(), 1u);
    EXPECT_EQ(issues[0].line, line);
    EXPECT_THAT(issues[0].reason, HasSubstr("nested deeper than " + limit + " levels"));
  }
  // The same through --set: read as text, not parsed as TOML.
  EXPECT_THAT(only_reason("", {"world.seed_position=" + repeated("[", 20000)}),
              HasSubstr("expected"));
}

TEST(JobFileErrors, NestingWithinTheLimitReachesTheParserAndTheChecks) {
  // 60 levels of arrays; strings and comments with brackets that do not count.
  const std::string toml = "[world]\nseed_position = " + repeated("[", 60) + repeated("]", 60) +
                           " # [[[[[[\n[experiment]\nname = \"" + repeated("[{", 100) +
                           "\"\nconditions = ['''" + repeated("[", 100) + "''']\n";
  const auto issues = issues_of(toml);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].key, "world.seed_position");
  EXPECT_THAT(issues[1].reason, HasSubstr("unknown condition"));
  for (const char* job : {"jobs/paper.toml", "jobs/quickstart.toml", "jobs/original-2016.toml"})
    EXPECT_FALSE(check_toml_text(read_text(source_path(job)))) << job;
}

TEST(JobFileErrors, BytesThatAreNotUtf8AreReportedByLineAndColumn) {
  const auto issues = issues_of(
      "[experiment]\nna\xff"
      "me = 1\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 2);
  EXPECT_THAT(issues[0].reason, HasSubstr("byte 0xFF at column 3 is not UTF-8"));
  EXPECT_EQ(invalid_utf8_offset("ok \xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), std::nullopt);
  EXPECT_EQ(invalid_utf8_offset("\xc0\xaf"), 0u);        // overlong
  EXPECT_EQ(invalid_utf8_offset("ab\xed\xa0\x80"), 2u);  // a surrogate
  EXPECT_EQ(invalid_utf8_offset("\xe2\x82"), 0u);        // truncated
}

// 99999999999999999999 used to be reported as 9223372036854775808.
TEST(JobFileErrors, AnIntegerTooLargeFor64BitsIsReportedAsWritten) {
  const auto issues = issues_of("[evolution]\npopulation = 99_999_999_999_999_999_999\n");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 2);
  EXPECT_THAT(issues[0].reason, HasSubstr("the integer 99_999_999_999_999_999_999 does not fit"));
  EXPECT_THAT(only_reason("[world]\nseed = -9223372036854775809\n"), HasSubstr("does not fit"));
  // The extremes, floats and dates are the parser's.
  EXPECT_FALSE(
      check_toml_text("a = 9223372036854775807\nb = -9223372036854775808\n"
                      "c = 1e400\nd = 1979-05-27T07:32:00Z\ne = 0x7FFFFFFFFFFFFFFFFF\n"));
}

// A NUL was cut off in the HDF5 attribute, a newline broke `benthic info`'s lines.
TEST(JobFileErrors, AnExperimentNameWithAControlCharacterIsRefused) {
  EXPECT_THAT(only_reason("[experiment]\nname = \"a\\u0000b\"\n"),
              HasSubstr("experiment.name holds the control character U+0000"));
  EXPECT_THAT(only_reason("[experiment]\nname = \"a\\nb\"\n"), HasSubstr("U+000A"));
  EXPECT_THAT(only_reason("", {"experiment.name=\"a\\rb\""}), HasSubstr("U+000D"));
  EXPECT_NO_THROW(parse_job("[experiment]\nname = \"tab\\there \u00e9\"\n", "job.toml"));
}

// 200,000 runs made set-up run for minutes, not stoppable, leaving a half-made directory.
TEST(JobFileErrors, MoreRunsOrGenomesThanOneExperimentHoldsAreRefusedAtValidation) {
  EXPECT_THAT(only_reason("[experiment]\nruns_per_condition = 50000\n"),
              HasSubstr("200000 runs (conditions x runs_per_condition), at most 1000"));
  EXPECT_THAT(only_reason("[experiment]\nruns_per_condition = 250\n"
                          "[evolution]\npopulation = 1000\n"),
              HasSubstr("1000 runs of 1000 genomes are 1000000 genomes per generation, at most "
                        "200000"));
  EXPECT_NO_THROW(parse_job("[experiment]\nruns_per_condition = 250\n", "job.toml"));
}

TEST(JobFileErrors, ADirectoryGivenAsTheJobFileIsNamedAsOne) {
  try {
    load_job(std::filesystem::temp_directory_path());
    FAIL() << "a directory was accepted";
  } catch (const JobFileError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_THAT(e.issues()[0].reason, HasSubstr("is a directory, not a job file"));
  }
}

// A job whose doubles need all 17 digits, and other non-default values.
ResolvedJob unusual_job(Preset preset) {
  const std::string name(enum_name(preset));
  return parse_job("preset = \"" + name + "\"\n", "job.toml",
                   {"world.dt=0.30000000000000004",
                    "world.seed_position=[0.3333333333333333, "
                    "-0.2857142857142857, 1e-5]",
                    "experiment.name=\"tab\\tquote\\\"\"", "evolution.population=57",
                    "world.seed=9000000000000000000", "growth.parallel_tolerance=1e-300"});
}

TEST(JobFileWriting, TomlReadsBackToIdenticalParamsForBothPresets) {
  for (const Preset preset : {Preset::paper, Preset::original_2016}) {
    const ResolvedJob job = unusual_job(preset);
    const std::string toml = job_to_toml(job);
    EXPECT_EQ(fingerprint(parse_job(toml, "written.toml").params), fingerprint(job.params)) << toml;
    EXPECT_EQ(fingerprint(parse_job(job_to_toml(job.params), "written.toml").params),
              fingerprint(job.params));
    const JobParams defaults = job_params(preset);
    EXPECT_EQ(fingerprint(parse_job(job_to_toml(defaults), "written.toml").params),
              fingerprint(defaults));
  }
}

TEST(JobFileWriting, TomlHasEveryKeyOnceWithItsOrigin) {
  const ResolvedJob job =
      parse_job("[evolution]\ngenerations = 5\n", "job.toml", {"evolution.population=30"});
  std::istringstream lines(job_to_toml(job));
  std::size_t commented = 0;
  std::map<std::string, std::string> origin_of_key;
  std::string section;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("[", 0) == 0) section = line.substr(1, line.size() - 2) + ".";
    const auto comment = line.find("  # ");
    if (line.empty() || line[0] == '#' || line[0] == '[' || comment == std::string::npos) continue;
    ++commented;
    origin_of_key[section + line.substr(0, line.find_first_of(" ="))] = line.substr(comment + 4);
  }
  EXPECT_EQ(commented, job_keys().size());
  EXPECT_EQ(origin_of_key.size(), job_keys().size());
  EXPECT_EQ(origin_of_key.at("preset"), "preset");
  EXPECT_EQ(origin_of_key.at("evolution.generations"), "file");
  EXPECT_EQ(origin_of_key.at("evolution.population"), "command line");
  EXPECT_EQ(origin_of_key.at("world.dt"), "preset");
}

TEST(JobFileWriting, JsonReadsBackToIdenticalParamsForBothPresets) {
  for (const Preset preset : {Preset::paper, Preset::original_2016}) {
    const JobParams params = unusual_job(preset).params;
    EXPECT_EQ(fingerprint(job_from_json(job_to_json(params))), fingerprint(params));
    EXPECT_EQ(fingerprint(job_from_json(job_to_json(job_params(preset)))),
              fingerprint(job_params(preset)));
  }
}

TEST(JobFileWriting, JsonWithOriginsGivesValueAndOriginOfEveryKey) {
  const ResolvedJob job =
      parse_job("[evolution]\ngenerations = 5\n", "job.toml", {"evolution.population=30"});
  const auto json = job_to_json_value(job);
  EXPECT_EQ(json["job"]["preset"], "paper");
  EXPECT_EQ(json["job"]["evolution"]["population"], 30);
  EXPECT_EQ(json["job"]["world"]["seed_position"], nlohmann::ordered_json({0.0, -80.0, 0.0}));
  EXPECT_EQ(json["origins"]["evolution"]["population"], "command line");
  EXPECT_EQ(json["origins"]["evolution"]["generations"], "file");
  EXPECT_EQ(json["origins"]["world"]["dt"], "preset");
  std::size_t keys = json["origins"].contains("preset") ? 1 : 0;
  for (const auto& [section, values] : json["origins"].items())
    if (values.is_object()) keys += values.size();
  EXPECT_EQ(keys, job_keys().size());
}

TEST(JobFileWriting, JsonIsCheckedLikeAJobFile) {
  try {
    job_from_json(R"({"evolution": {"populaton": 3}})", "run.h5");
    FAIL() << "an unknown key was accepted";
  } catch (const JobFileError& e) {
    ASSERT_EQ(e.issues().size(), 1u);
    EXPECT_THAT(e.issues()[0].message(), HasSubstr("run.h5: evolution.populaton: unknown key"));
  }
  EXPECT_THROW(job_from_json("{not json"), JobFileError);
}

TEST(ShippedJobs, PaperJobIsThePaperPresetWithItsExperimentName) {
  JobParams expected = job_params(Preset::paper);
  expected.experiment.name = "paper";
  const ResolvedJob job = load_job(source_path("jobs/paper.toml"));
  EXPECT_EQ(fingerprint(job.params), fingerprint(expected));
  EXPECT_EQ(job.origins.at("evolution.generations"), Origin::file);
  EXPECT_EQ(job.params.experiment.runs_per_condition * job.params.experiment.conditions.size(),
            40u);
}

TEST(ShippedJobs, Original2016JobIsTheOriginal2016Preset) {
  const ResolvedJob job = load_job(source_path("jobs/original-2016.toml"));
  EXPECT_EQ(fingerprint(job.params), fingerprint(job_params(Preset::original_2016)));
  EXPECT_EQ(job.params.evo.evolution.generations, 401);
  EXPECT_THAT(job.params.experiment.conditions, ElementsAre("survival", "nm0", "nm1", "nm2"));
}

TEST(ShippedJobs, QuickstartIsASmallPaperExperiment) {
  const JobParams p = load_job(source_path("jobs/quickstart.toml")).params;
  EXPECT_EQ(p.preset, Preset::paper);
  EXPECT_THAT(p.experiment.conditions, ElementsAre("survival", "nm0"));
  EXPECT_EQ(p.experiment.runs_per_condition, 2);
  EXPECT_EQ(p.evo.evolution.population, 20);
  EXPECT_EQ(p.evo.evolution.generations, 8);
  EXPECT_EQ(p.world.simulation.duration, 100.0);
}

TEST(Reference, HasEveryKeyOnceWithTypeAndBothDefaults) {
  const auto keys = key_reference();
  ASSERT_EQ(keys.size(), job_keys().size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string dotted =
        keys[i].section.empty() ? keys[i].key : keys[i].section + "." + keys[i].key;
    EXPECT_EQ(dotted, job_keys()[i]);
    EXPECT_FALSE(keys[i].type.empty()) << dotted;
    EXPECT_FALSE(keys[i].doc.empty()) << dotted;
  }
  const auto sources = std::find_if(keys.begin(), keys.end(), [](const KeyReference& k) {
    return k.section == "nutrient" && k.key == "sources";
  });
  ASSERT_NE(sources, keys.end());
  EXPECT_EQ(sources->paper, "200");
  EXPECT_EQ(sources->original_2016, "180");
  EXPECT_EQ(sources->range, "[1, 1000000]");
}

TEST(Reference, DocsJobFileHoldsTheCurrentGeneratedReference) {
  const std::string docs = read_text(source_path("docs/job-file.md"));
  EXPECT_NE(docs.find(reference_markdown()), std::string::npos)
      << "docs/job-file.md is out of date: run `benthic reference --update docs/job-file.md`";
  EXPECT_EQ(with_current_reference(docs), docs);
  for (const auto& key : key_reference())
    EXPECT_THAT(docs, HasSubstr("| `" + key.key + "` |")) << key.section;
}

TEST(Reference, UpdateReplacesOnlyTheGeneratedPart) {
  const std::string stale = "intro\n" + std::string(reference_begin_marker) + "\nold table\n" +
                            std::string(reference_end_marker) + "\noutro\n";
  EXPECT_EQ(with_current_reference(stale), "intro\n" + reference_markdown() + "outro\n");
  EXPECT_THROW(with_current_reference("no markers"), std::invalid_argument);
}

}  // namespace
}  // namespace benthic
