// Genome files (docs/genome-file.md, SPEC.md §10): round trips of the project's format, the
// import of the 2016 program's files, the bias-dropping warning, and one clear error per kind of
// bad file.
#include "io/genome/genome_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <string>

#include "engine/grn/random_genome.hpp"

namespace benthic {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::filesystem::path kSamples =
    std::filesystem::path(BENTHIC_SOURCE_DIR) / "tests" / "data" / "genomes";

GrnParams paper_grn() {
  return world_params(Preset::paper).grn;
}
GrnParams original_grn() {
  return world_params(Preset::original_2016).grn;
}

// A scratch directory of this test process, removed at the end.
class GenomeFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("benthic_genome_file_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Loading `text` fails with one GenomeFileError naming the file and containing `problem`.
  void expect_error(const std::string& text, const GrnParams& params, const std::string& problem) {
    const std::filesystem::path path = write("bad.json", text);
    try {
      load_genome(path, params);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const GenomeFileError& e) {
      EXPECT_THAT(e.what(), AllOf(HasSubstr(path.string()), HasSubstr(problem))) << text;
    }
  }

  std::filesystem::path dir_;
};

std::string sample_text(const std::string& name) {
  std::ifstream in(kSamples / name, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A valid project-format document with one field replaced by `value` (a JSON text).
std::string project_with(const std::string& key, const std::string& value) {
  nlohmann::json doc = nlohmann::json::parse(sample_text("small_paper.json"));
  doc[key] = nlohmann::json::parse(value);
  return doc.dump();
}

std::string project_with_input_tag(const std::string& tag, const std::string& value) {
  nlohmann::json doc = nlohmann::json::parse(sample_text("small_paper.json"));
  doc["inputs"][3][tag] = nlohmann::json::parse(value);
  return doc.dump();
}

// The 2016 sample with the JSON pointer `pointer` replaced by `value`, or removed if empty.
std::string original_with(const std::string& pointer, const std::string& value) {
  nlohmann::json doc = nlohmann::json::parse(sample_text("original_2016_regul.json"));
  const nlohmann::json::json_pointer at(pointer);
  if (value.empty())
    doc[at.parent_pointer()].erase(at.back());
  else
    doc[at] = nlohmann::json::parse(value);
  return doc.dump();
}

// ---- Round trips. ----

TEST(GenomeJson, WriteThenReadGivesTheSameGenomeBitForBit) {
  for (const GrnParams& params : {paper_grn(), original_grn()})
    for (int regulatory : {0, 1, 50}) {
      RandomStream random(17, Purpose::test, static_cast<std::uint64_t>(regulatory));
      for (int i = 0; i < 20; ++i) {
        Genome g = random_genome(params, RandomGenomeShape{regulatory, 0.5, 2.0}, random);
        if (i == 0) g.beta = 0.1 + 0.2;  // 0.30000000000000004: 17 significant digits
        if (i == 1) g.delta = std::nextafter(2.0, 0.0);
        if (i == 2) g.beta = 5e-324;  // the smallest subnormal
        const Genome back = genome_from_json(genome_to_json(g), params);
        ASSERT_EQ(back, g) << genome_to_json(g);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(back.beta), std::bit_cast<std::uint64_t>(g.beta));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(back.delta), std::bit_cast<std::uint64_t>(g.delta));
      }
    }
}

TEST(GenomeJson, WritesOneNamedProteinPerLine) {
  const Genome g = load_genome(kSamples / "small_paper.json", paper_grn()).genome;
  const std::string text = genome_to_json(g);
  EXPECT_THAT(text, HasSubstr("\n    {\"name\": \"cn1\", \"id\": 32, \"enh\": 7, \"inh\": 19},\n"));
  EXPECT_THAT(text, HasSubstr("\n    {\"name\": \"r1\", \"id\": 21, \"enh\": 9, \"inh\": 28}\n"));
  EXPECT_THAT(text, HasSubstr("\"format\": \"benthic-genome\""));
  EXPECT_THAT(text, HasSubstr("\"beta\": 1.375,"));
  EXPECT_THAT(genome_to_json(Genome{g.inputs, g.outputs, {}, 1, 1}),
              HasSubstr("\"regulatory\": []"));
}

TEST(GenomeJson, OriginMetadataRoundTrips) {
  const Genome g = load_genome(kSamples / "small_paper.json", paper_grn()).genome;
  const nlohmann::json origin = {{"run", "nm1-3"},
                                 {"generation", 299},
                                 {"survival", 417.25},
                                 {"parents", {12, 40}},
                                 {"nested", {{"a", {{"b", nullptr}}}}}};
  const LoadedGenome back = read_genome(genome_to_json(g, origin), paper_grn(), "text");
  EXPECT_EQ(back.genome, g);
  EXPECT_EQ(back.origin, origin);
  EXPECT_TRUE(read_genome(genome_to_json(g), paper_grn(), "text").origin.is_null());
}

TEST_F(GenomeFileTest, SaveThenLoadGivesTheSameGenome) {
  RandomStream random(3, Purpose::test);
  const Genome g = random_genome(original_grn(), RandomGenomeShape{7, 0.5, 2.0}, random);
  const std::filesystem::path path = dir_ / "saved.json";
  save_genome(path, g, {{"why", "test"}});
  const LoadedGenome loaded = load_genome(path, original_grn());
  EXPECT_EQ(loaded.genome, g);
  EXPECT_EQ(loaded.format, GenomeFormat::benthic);
  EXPECT_EQ(loaded.origin["why"], "test");
  EXPECT_TRUE(loaded.warnings.empty());
}

// ---- The samples. ----

TEST(GenomeFile, ReadsTheProjectSample) {
  const LoadedGenome loaded = load_genome(kSamples / "small_paper.json", paper_grn());
  const Genome& g = loaded.genome;
  EXPECT_EQ(loaded.format, GenomeFormat::benthic);
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(g.beta, 1.375);
  EXPECT_EQ(g.delta, 0.8125);
  ASSERT_EQ(g.inputs.size(), 9u);
  EXPECT_EQ(g.inputs[static_cast<int>(Input::cl)], (Protein{32, 7, 19}));  // "cn1"
  ASSERT_EQ(g.outputs.size(), static_cast<std::size_t>(kOutputs));
  EXPECT_EQ(g.outputs[static_cast<int>(Output::sT)], (Protein{26, 29, 13}));  // "st"
  ASSERT_EQ(g.regulatory.size(), 2u);
  EXPECT_EQ(g.regulatory[1], (Protein{21, 9, 28}));
  EXPECT_EQ(loaded.origin["note"], "hand-written sample for tests/io/genome_file_test.cpp");
}

TEST(GenomeFile, ImportsThe2016FileByNameWithRegulatoryProteinsInNumericOrder) {
  const LoadedGenome loaded = load_genome(kSamples / "original_2016_regul.json", original_grn());
  const Genome& g = loaded.genome;
  EXPECT_EQ(loaded.format, GenomeFormat::original_2016);
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(g.beta, 1.4142135623730951);
  EXPECT_EQ(g.delta, 0.7071067811865476);
  // The file's keys are sorted by name (bias, c0, c1, c2, cn0, ...): the import reorders them.
  ASSERT_EQ(g.inputs.size(), 10u);
  EXPECT_EQ(g.inputs[static_cast<int>(Input::c0)], (Protein{3, 29, 11}));
  EXPECT_EQ(g.inputs[static_cast<int>(Input::n)], (Protein{0, 31, 25}));   // "n0"
  EXPECT_EQ(g.inputs[static_cast<int>(Input::l)], (Protein{32, 9, 14}));   // "n1"
  EXPECT_EQ(g.inputs[static_cast<int>(Input::cn)], (Protein{22, 5, 18}));  // "cn0"
  EXPECT_EQ(g.inputs[static_cast<int>(Input::t)], (Protein{6, 12, 1}));
  EXPECT_EQ(g.inputs[static_cast<int>(Input::p)], (Protein{19, 26, 30}));
  EXPECT_EQ(g.inputs[static_cast<int>(Input::bias)], (Protein{16, 16, 16}));
  EXPECT_EQ(g.outputs[static_cast<int>(Output::o0)], (Protein{4, 19, 31}));
  EXPECT_EQ(g.outputs[static_cast<int>(Output::oN)], (Protein{31, 7, 23}));  // "on"
  EXPECT_EQ(g.outputs[static_cast<int>(Output::a)], (Protein{24, 17, 8}));
  EXPECT_EQ(g.outputs[static_cast<int>(Output::pd)], (Protein{7, 32, 9}));
  // r0, r1, r2, r10, although the file has them as r0, r1, r10, r2.
  ASSERT_EQ(g.regulatory.size(), 4u);
  EXPECT_EQ(g.regulatory[0], (Protein{5, 8, 21}));
  EXPECT_EQ(g.regulatory[1], (Protein{30, 13, 7}));
  EXPECT_EQ(g.regulatory[2], (Protein{18, 3, 26}));
  EXPECT_EQ(g.regulatory[3], (Protein{2, 28, 15}));
}

TEST(GenomeFile, ImportsThe2016FileWithNullRegulatoryProteins) {
  const LoadedGenome loaded = load_genome(kSamples / "original_2016_no_regul.json", original_grn());
  EXPECT_TRUE(loaded.genome.regulatory.empty());
  EXPECT_EQ(loaded.genome.beta, 0.5);
  EXPECT_EQ(loaded.genome.delta, 2.0);
  EXPECT_EQ(loaded.genome.inputs[static_cast<int>(Input::c1)], (Protein{32, 32, 32}));
}

TEST(GenomeFile, A2016ImportWrittenInTheProjectFormatReadsBackEqual) {
  for (const char* name : {"original_2016_regul.json", "original_2016_no_regul.json"}) {
    const Genome imported = load_genome(kSamples / name, original_grn()).genome;
    EXPECT_EQ(genome_from_json(genome_to_json(imported), original_grn()), imported) << name;
  }
}

// ---- The bias input. ----

TEST(GenomeFile, ImportingTheBiasIntoANineInputWorldDropsItWithAWarning) {
  const std::filesystem::path path = kSamples / "original_2016_regul.json";
  const LoadedGenome with_bias = load_genome(path, original_grn());
  const LoadedGenome without = load_genome(path, paper_grn());
  ASSERT_EQ(without.genome.inputs.size(), 9u);
  EXPECT_TRUE(std::equal(without.genome.inputs.begin(), without.genome.inputs.end(),
                         with_bias.genome.inputs.begin()));
  EXPECT_EQ(without.genome.outputs, with_bias.genome.outputs);
  EXPECT_EQ(without.genome.regulatory, with_bias.genome.regulatory);
  ASSERT_EQ(without.warnings.size(), 1u);
  EXPECT_THAT(without.warnings[0],
              AllOf(HasSubstr(path.string()), HasSubstr("bias"), HasSubstr("dropped")));
}

TEST(GenomeJson, FromJsonRefusesToDropTheBias) {
  const Genome with_bias =
      load_genome(kSamples / "original_2016_regul.json", original_grn()).genome;
  try {
    genome_from_json(genome_to_json(with_bias), paper_grn());
    ADD_FAILURE() << "the bias was dropped silently";
  } catch (const GenomeFileError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bias"));
  }
}

TEST_F(GenomeFileTest, AFileWithoutTheBiasIsAnErrorInATenInputWorld) {
  expect_error(sample_text("small_paper.json"), original_grn(), "input 'bias' is missing");
  expect_error(original_with("/proteins/input/bias", ""), original_grn(),
               "input 'bias' is missing");
}

// ---- Errors: one GenomeFileError naming the file and the problem. ----

TEST_F(GenomeFileTest, NotJson) {
  expect_error("{\"format\": \"benthic-genome\",", paper_grn(), "not valid JSON");
  expect_error("[world]\nseed = 3\n", paper_grn(), "not valid JSON");
  expect_error("", paper_grn(), "empty");
  expect_error(std::string("\0\1\2\3garbage", 11), paper_grn(), "not valid JSON");
}

TEST_F(GenomeFileTest, JsonOfAnotherShape) {
  expect_error("[1, 2, 3]", paper_grn(), "expected a JSON object, found array");
  expect_error("{\"seed\": 3, \"cells\": []}", paper_grn(), "JSON of another shape");
  expect_error(project_with("format", "\"benthic-trajectory\""), paper_grn(),
               "unknown \"format\" \"benthic-trajectory\"");
  expect_error(project_with("version", "2"), paper_grn(), "format version 2 is not supported");
  expect_error(project_with("deltas", "1.0"), paper_grn(),
               "unknown key 'deltas' (did you mean 'delta'?)");
  expect_error(project_with("inputs", "{}"), paper_grn(), "\"inputs\" must be an array");
  expect_error(original_with("/params", ""), paper_grn(), "\"params\" is missing");
  expect_error(original_with("/params", "[1.0]"), paper_grn(), "\"params\" must be [beta, delta]");
  expect_error(original_with("/proteins/regul", ""), paper_grn(), "\"regul\" is missing");
  expect_error(original_with("/proteins/regul", "[]"), paper_grn(), "must be null or an object");
  expect_error(original_with("/proteins/input/c0/coords", "[1, 2]"), paper_grn(),
               "input 'c0' \"coords\" must be [id, enh, inh]");
}

TEST_F(GenomeFileTest, MissingUnknownOrRepeatedProtein) {
  nlohmann::json doc = nlohmann::json::parse(sample_text("small_paper.json"));
  doc["inputs"].erase(6);  // cn1
  expect_error(doc.dump(), paper_grn(), "input 'cn1' is missing");
  expect_error(original_with("/proteins/output/st", ""), paper_grn(), "output 'st' is missing");
  expect_error(original_with("/proteins/output/std", "{\"coords\": [1, 2, 3]}"), paper_grn(),
               "unknown output 'std' (did you mean 'st'?)");
  doc = nlohmann::json::parse(sample_text("small_paper.json"));
  doc["outputs"][1]["name"] = "o0";
  expect_error(doc.dump(), paper_grn(), "output 'o0' appears twice");
  expect_error(original_with("/proteins/regul/x3", "{\"coords\": [1, 2, 3]}"), paper_grn(),
               "regulatory protein 'x3' is not named r0, r1, ...");
  expect_error(original_with("/proteins/regul/r01", "{\"coords\": [1, 2, 3]}"), paper_grn(),
               "repeats the number of another");  // r01 and r1
  doc = nlohmann::json::parse(sample_text("small_paper.json"));
  doc["regulatory"][0].erase("inh");
  expect_error(doc.dump(), paper_grn(), "regulatory[0]: \"inh\" is missing");
}

TEST_F(GenomeFileTest, TagOutOfRangeOrNotAnInteger) {
  expect_error(project_with_input_tag("enh", "33"), paper_grn(),
               "input 'n0' \"enh\" is 33, outside [0, 32]");
  expect_error(project_with_input_tag("id", "-1"), paper_grn(), "\"id\" is -1, outside [0, 32]");
  expect_error(project_with_input_tag("inh", "3.5"), paper_grn(), "must be an integer, found 3.5");
  expect_error(project_with_input_tag("inh", "\"7\""), paper_grn(), "must be an integer");
  expect_error(original_with("/proteins/regul/r2/coords", "[1, 40, 2]"), paper_grn(),
               "regulatory protein 'r2' enh is 40, outside [0, 32]");
  // The bound is the world's precision.
  GrnParams coarse = paper_grn();
  coarse.precision = 16;
  expect_error(sample_text("small_paper.json"), coarse, "outside [0, 16]");
  // An integral number written as a float is an integer.
  EXPECT_EQ(read_genome(project_with_input_tag("id", "7.0"), paper_grn(), "text")
                .genome.inputs[static_cast<int>(Input::n)]
                .id,
            7);
}

TEST_F(GenomeFileTest, CoefficientsNotNumbers) {
  expect_error(project_with("beta", "\"1.5\""), paper_grn(), "\"beta\" must be a number");
  expect_error(project_with("delta", "null"), paper_grn(), "\"delta\" must be a number");
  std::string overflow = sample_text("small_paper.json");
  overflow.replace(overflow.find("1.375"), 5, "1e999");
  expect_error(overflow, paper_grn(), "not valid JSON: number overflow parsing '1e999'");
  expect_error(original_with("/params", "[1.0, \"x\"]"), paper_grn(),
               "delta (\"params\"[1]) must be a number");
}

// A duplicate key used to win silently (the last one); beta and delta took any finite value
// (-9.2e18 ran); 10^5 regulatory proteins loaded and ran for the whole wall budget.
TEST_F(GenomeFileTest, ADuplicateKeyIsRefusedByName) {
  std::string twice = sample_text("small_paper.json");
  twice.insert(twice.find("\"beta\""), "\"beta\": 1.5, ");
  expect_error(twice, paper_grn(), "the key 'beta' appears twice in one object");
  std::string nested = sample_text("original_2016_regul.json");
  nested.insert(nested.find("\"coords\""), "\"coords\":[1,2,3],");
  expect_error(nested, paper_grn(), "the key 'coords' appears twice");
  // The same key in two different objects is fine.
  EXPECT_NO_THROW(read_genome(sample_text("small_paper.json"), paper_grn(), "text"));
}

TEST_F(GenomeFileTest, CoefficientsOutsideTheRangeEvolutionAllowsAreRefusedWithTheRange) {
  expect_error(project_with("beta", "-9.2e18"), paper_grn(),
               "\"beta\" is -9.2e+18, outside [0.0, 100.0]");
  expect_error(project_with("delta", "100.5"), paper_grn(),
               "\"delta\" is 100.5, outside [0.0, 100.0]");
  expect_error(original_with("/params/0", "-1"), paper_grn(),
               "beta (\"params\"[0]) is -1, outside");
  EXPECT_NO_THROW(read_genome(project_with("beta", "100"), paper_grn(), "text"));
  EXPECT_NO_THROW(read_genome(project_with("delta", "0"), paper_grn(), "text"));
}

TEST_F(GenomeFileTest, MoreRegulatoryProteinsThanAnyCapAreRefused) {
  nlohmann::json doc = nlohmann::json::parse(sample_text("small_paper.json"));
  const nlohmann::json protein = doc["outputs"][0];
  nlohmann::json many = nlohmann::json::array();
  for (std::size_t i = 0; i <= kMaxRegulatoryProteins; ++i) {
    nlohmann::json p = protein;
    p.erase("name");
    many.push_back(p);
  }
  doc["regulatory"] = many;
  expect_error(doc.dump(), paper_grn(), "10001 regulatory proteins, at most 10000");
  nlohmann::json original = nlohmann::json::parse(sample_text("original_2016_regul.json"));
  nlohmann::json regul = nlohmann::json::object();
  for (std::size_t i = 0; i <= kMaxRegulatoryProteins; ++i)
    regul[std::string(1, 'r').append(std::to_string(i))] = original["proteins"]["output"]["a"];
  original["proteins"]["regul"] = regul;
  expect_error(original.dump(), paper_grn(), "10001 regulatory proteins, at most 10000");
}

TEST_F(GenomeFileTest, AnHdf5FileGivenByMistake) {
  const std::filesystem::path path = dir_ / "run.h5";
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  H5Fclose(file);
  try {
    load_genome(path, paper_grn());
    ADD_FAILURE() << "an HDF5 file was read as a genome";
  } catch (const GenomeFileError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path.string()), HasSubstr("HDF5 file")));
  }
}

TEST_F(GenomeFileTest, MissingFileOrDirectory) {
  EXPECT_THROW(load_genome(dir_ / "absent.json", paper_grn()), GenomeFileError);
  try {
    load_genome(dir_, paper_grn());
    ADD_FAILURE() << "a directory was read as a genome";
  } catch (const GenomeFileError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(dir_.string()), HasSubstr("directory")));
  }
}

TEST(GenomeJson, RefusesToWriteAGenomeItCouldNotRead) {
  Genome g = load_genome(kSamples / "small_paper.json", paper_grn()).genome;
  g.beta = std::nan("");
  EXPECT_THROW(genome_to_json(g), GenomeFileError);
  g.beta = 1;
  g.outputs.pop_back();
  EXPECT_THROW(genome_to_json(g), GenomeFileError);
}

}  // namespace
}  // namespace benthic
