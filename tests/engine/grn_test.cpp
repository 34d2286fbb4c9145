// The artificial GRN (SPEC.md §6): the weights and the dynamics against a hand-computed example
// and against a plain long-double implementation written from the spec's text; the batched step
// against the per-cell step, bit for bit; random genomes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/grn/network.hpp"
#include "engine/grn/random_genome.hpp"

namespace benthic {
namespace {

GrnParams paper_grn() {
  return world_params(Preset::paper).grn;
}
GrnParams original_grn() {
  return world_params(Preset::original_2016).grn;
}

// A genome whose inputs, regulatory proteins and outputs each share one set of tags.
Genome uniform_genome(const GrnParams& params, Protein input, Protein regulatory,
                      int regulatory_count, Protein output, double beta, double delta) {
  Genome g;
  g.inputs.assign(grn_input_count(params), input);
  g.regulatory.assign(regulatory_count, regulatory);
  g.outputs.assign(kOutputs, output);
  g.beta = beta;
  g.delta = delta;
  return g;
}

Genome random_test_genome(const GrnParams& params, int regulatory, std::uint64_t seed,
                          double beta_max = 2.0) {
  RandomStream random(seed, Purpose::test, static_cast<std::uint64_t>(regulatory));
  return random_genome(params, RandomGenomeShape{regulatory, 0.5, beta_max}, random);
}

void set_inputs(const GrnNetwork& net, Eigen::Ref<Eigen::VectorXd> c, RandomStream& random) {
  for (int i = 0; i < net.input_count(); ++i) c[i] = random.uniform();
}

double target_sum(const GrnNetwork& net, const Eigen::VectorXd& c) {
  return c.tail(net.target_count()).sum();
}

// ---- A reference implementation, written from SPEC §6 with plain loops and long double. ----

enum class Kind { input, regulatory, output };
struct TypedProtein {
  Kind kind;
  Protein tags;
};

struct ReferenceState {
  std::vector<long double> inputs, regulatory, outputs;
};

class ReferenceGrn {
 public:
  ReferenceGrn(const Genome& g, const GrnParams& params) : genome_(g), params_(params) {
    for (const Protein& p : g.inputs) all_.push_back({Kind::input, p});
    for (const Protein& p : g.outputs) all_.push_back({Kind::output, p});
    for (const Protein& p : g.regulatory) all_.push_back({Kind::regulatory, p});
    max_enh_ = max_inh_ = std::numeric_limits<int>::min();
    for (const TypedProtein& j : all_)
      for (const TypedProtein& k : all_) {
        max_enh_ = std::max(max_enh_, enhancing_affinity(j.tags, k.tags));
        max_inh_ = std::max(max_inh_, inhibiting_affinity(j.tags, k.tags));
      }
  }

  int enhancing_affinity(const Protein& target, const Protein& regulator) const {
    return params_.affinity == AffinityRule::paper
               ? params_.precision - std::abs(target.enh - regulator.id)
               : params_.precision - std::abs(regulator.enh - target.id);
  }
  int inhibiting_affinity(const Protein& target, const Protein& regulator) const {
    return params_.affinity == AffinityRule::paper
               ? params_.precision - std::abs(target.inh - regulator.id)
               : params_.precision - std::abs(regulator.inh - target.id);
  }
  long double enhancing_weight(const Protein& target, const Protein& regulator) const {
    return std::exp(static_cast<long double>(genome_.beta) * enhancing_affinity(target, regulator) -
                    max_enh_);
  }
  long double inhibiting_weight(const Protein& target, const Protein& regulator) const {
    return std::exp(
        static_cast<long double>(genome_.beta) * inhibiting_affinity(target, regulator) - max_inh_);
  }
  int max_enhancing() const { return max_enh_; }
  int max_inhibiting() const { return max_inh_; }

  // One step; `scale` receives max_j (delta / N) (g_j + h_j) / sum, the size of the rounding
  // errors a double implementation makes.
  ReferenceState step(const ReferenceState& s, long double* scale = nullptr) const {
    const long double rate = static_cast<long double>(genome_.delta) / all_.size();
    auto regulate = [&](const Protein& target, long double c, long double& gh) {
      long double g = 0, h = 0;
      for (std::size_t k = 0; k < genome_.inputs.size(); ++k) {
        g += s.inputs[k] * enhancing_weight(target, genome_.inputs[k]);
        h += s.inputs[k] * inhibiting_weight(target, genome_.inputs[k]);
      }
      for (std::size_t k = 0; k < genome_.regulatory.size(); ++k) {
        g += s.regulatory[k] * enhancing_weight(target, genome_.regulatory[k]);
        h += s.regulatory[k] * inhibiting_weight(target, genome_.regulatory[k]);
      }
      gh = std::max(gh, rate * (g + h));
      return std::max(0.0L, c + rate * (g - h));
    };
    ReferenceState next = s;
    long double gh = 0;
    for (std::size_t j = 0; j < next.regulatory.size(); ++j)
      next.regulatory[j] = regulate(genome_.regulatory[j], s.regulatory[j], gh);
    for (std::size_t j = 0; j < next.outputs.size(); ++j)
      next.outputs[j] = regulate(genome_.outputs[j], s.outputs[j], gh);
    long double sum = 0;
    for (long double c : next.regulatory) sum += c;
    for (long double c : next.outputs) sum += c;
    if (sum != 0) {
      for (long double& c : next.regulatory) c /= sum;
      for (long double& c : next.outputs) c /= sum;
    }
    if (scale) *scale = sum != 0 ? gh / sum : gh;
    return next;
  }

 private:
  Genome genome_;
  GrnParams params_;
  std::vector<TypedProtein> all_;
  int max_enh_, max_inh_;
};

ReferenceState reference_state(const GrnNetwork& net, const Eigen::VectorXd& c) {
  ReferenceState s;
  for (int i = 0; i < net.input_count(); ++i) s.inputs.push_back(c[i]);
  for (int r = 0; r < net.regulatory_count(); ++r) s.regulatory.push_back(c[net.regulatory_row(r)]);
  for (int o = 0; o < kOutputs; ++o) s.outputs.push_back(c[net.output_row(static_cast<Output>(o))]);
  return s;
}

// ---- Hand-computed example. ----

// 9 inputs with tags (4, 10, 20), one regulatory protein (8, 4, 30), 13 outputs (16, 6, 8);
// precision 32, paper affinities: u+ = 32 - |enh_target - id_regulator|, likewise u-.
//   regulatory <- input: u+ = 32, u- = 6;   regulatory <- regulatory: u+ = 28, u- = 10
//   output <- input:     u+ = 30, u- = 28;  output <- regulatory:     u+ = 30, u- = 32
// u+_max = 32 (regulatory enh 4 against input id 4), u-_max = 32 (output inh 8 against
// regulatory id 8). Every output has the same tags, so all outputs keep one common value.
struct HandExample {
  double beta, delta, input;
  long double weight(int u) const { return std::exp(static_cast<long double>(beta) * u - 32); }
  // (regulatory, each output) after one step from (regulatory, each output).
  std::pair<long double, long double> step(long double reg, long double out) const {
    const long double rate = delta / 23.0L, inputs = 9 * static_cast<long double>(input);
    const long double g_reg = weight(32) * inputs + weight(28) * reg;
    const long double h_reg = weight(6) * inputs + weight(10) * reg;
    const long double g_out = weight(30) * inputs + weight(30) * reg;
    const long double h_out = weight(28) * inputs + weight(32) * reg;
    const long double new_reg = std::max(0.0L, reg + rate * (g_reg - h_reg));
    const long double new_out = std::max(0.0L, out + rate * (g_out - h_out));
    const long double sum = new_reg + 13 * new_out;
    return {new_reg / sum, new_out / sum};
  }
};

Genome hand_genome(double beta, double delta) {
  return uniform_genome(paper_grn(), {4, 10, 20}, {8, 4, 30}, 1, {16, 6, 8}, beta, delta);
}

TEST(GrnNetwork, TwoStepsMatchTheHandComputedExample) {
  const HandExample hand{1.05, 0.9, 0.3};
  const GrnNetwork net(hand_genome(hand.beta, hand.delta), paper_grn());
  ASSERT_EQ(net.protein_count(), 23);
  EXPECT_EQ(net.max_enhancing_affinity(), 32);
  EXPECT_EQ(net.max_inhibiting_affinity(), 32);

  Eigen::VectorXd c = net.initial_concentrations();
  c.head(net.input_count()).setConstant(hand.input);
  std::pair<long double, long double> expected{0.5L, 0.5L};
  for (int step = 0; step < 2; ++step) {
    net.step_cell(c);
    expected = hand.step(expected.first, expected.second);
    EXPECT_NEAR(c[net.regulatory_row(0)], expected.first, 1e-15) << "step " << step;
    for (int o = 0; o < kOutputs; ++o)
      EXPECT_NEAR(c[net.output_row(static_cast<Output>(o))], expected.second, 1e-15)
          << "step " << step << ", output " << o;
  }
  // The example moves: the regulatory protein gains and the outputs lose, then gain again.
  EXPECT_NEAR(static_cast<double>(expected.first), 0.3442070170405849, 1e-12);
  EXPECT_NEAR(static_cast<double>(expected.second), 0.05044561407380116, 1e-12);
}

TEST(GrnNetwork, NegativeConcentrationsAreClampedToZeroBeforeNormalising) {
  // With beta 1.2 the outputs' inhibition wins: they are clamped to 0, the regulatory protein
  // then holds the whole sum.
  const GrnNetwork net(hand_genome(1.2, 0.9), paper_grn());
  Eigen::VectorXd c = net.initial_concentrations();
  c.head(net.input_count()).setConstant(0.3);
  net.step_cell(c);
  EXPECT_EQ(c[net.regulatory_row(0)], 1.0);
  for (int o = 0; o < kOutputs; ++o) EXPECT_EQ(c[net.output_row(static_cast<Output>(o))], 0.0);
}

TEST(GrnNetwork, AllTargetsAtZeroSkipTheNormalisation) {
  // u+ = 0 for every pair (w+ = 1), u- = 32 for every pair (w- = e^16): every target goes
  // negative, is clamped to 0, and the zero sum leaves them at 0 instead of dividing by it.
  const GrnNetwork net(uniform_genome(paper_grn(), {0, 32, 0}, {0, 32, 0}, 2, {0, 32, 0}, 1.5, 1),
                       paper_grn());
  Eigen::VectorXd c = net.initial_concentrations();
  net.step_cell(c);
  for (int t = 0; t < net.target_count(); ++t) EXPECT_EQ(c[net.input_count() + t], 0.0);
}

TEST(GrnNetwork, ANaNInputPropagatesToTheOutputs) {
  const GrnNetwork net(random_test_genome(paper_grn(), 3, 1), paper_grn());
  Eigen::VectorXd c = net.initial_concentrations();
  c[net.input_row(Input::p)] = std::numeric_limits<double>::quiet_NaN();
  net.step_cell(c);
  EXPECT_TRUE(std::isnan(c[net.output_row(Output::d0)]));
}

// ---- Weights. ----

TEST(GrnNetwork, WeightsAreExpOfBetaTimesAffinityMinusTheMaximum) {
  // Regulatory <- input has u+ = 32 = u+_max: exp(1.05 * 32 - 32) = e^1.6, where the other
  // reading, exp(beta (u - u_max)), would give 1.
  const GrnNetwork net(hand_genome(1.05, 0.9), paper_grn());
  EXPECT_DOUBLE_EQ(net.enhancing_weight(0, 0), std::exp(1.05 * 32 - 32));
  EXPECT_NEAR(net.enhancing_weight(0, 0), std::exp(1.6), 1e-13);
  // Output (target 1) <- regulatory (regulator 9): u+ = 30, u- = 32.
  EXPECT_DOUBLE_EQ(net.enhancing_weight(1, 9), std::exp(1.05 * 30 - 32));
  EXPECT_DOUBLE_EQ(net.inhibiting_weight(1, 9), std::exp(1.05 * 32 - 32));
}

TEST(GrnNetwork, WeightsMatchTheReferenceForBothAffinityRules) {
  for (const GrnParams& params : {paper_grn(), original_grn()})
    for (int regulatory : {0, 1, 7, 50}) {
      const Genome g = random_test_genome(params, regulatory, 11);
      const GrnNetwork net(g, params);
      const ReferenceGrn ref(g, params);
      EXPECT_EQ(net.max_enhancing_affinity(), ref.max_enhancing());
      EXPECT_EQ(net.max_inhibiting_affinity(), ref.max_inhibiting());
      std::vector<Protein> regulators(g.inputs), targets(g.regulatory);
      regulators.insert(regulators.end(), g.regulatory.begin(), g.regulatory.end());
      targets.insert(targets.end(), g.outputs.begin(), g.outputs.end());
      for (int t = 0; t < net.target_count(); ++t)
        for (int k = 0; k < net.regulator_count(); ++k) {
          const long double w_enh = ref.enhancing_weight(targets[t], regulators[k]);
          const long double w_inh = ref.inhibiting_weight(targets[t], regulators[k]);
          // The double argument beta u - u_max (up to 64) is rounded to 7e-15.
          EXPECT_NEAR(net.enhancing_weight(t, k) / w_enh, 1.0, 2e-14);
          EXPECT_NEAR(net.inhibiting_weight(t, k) / w_inh, 1.0, 2e-14);
        }
    }
}

TEST(GrnNetwork, TheTwoAffinityRulesSwapTheRolesOfTheTags) {
  // paper: the target's enh / inh against the regulator's id; original-2016: the regulator's
  // enh / inh against the target's id. Regulator: input c0 (regulator 0); target: output o0
  // (target 0 without regulatory proteins).
  GrnParams paper = paper_grn(), original = paper_grn();
  original.affinity = AffinityRule::original_2016;
  Genome g = uniform_genome(paper, {0, 16, 16}, {}, 0, {0, 16, 16}, 0.75, 1);
  g.inputs[0] = {10, 3, 25};   // the regulator
  g.outputs[0] = {7, 20, 12};  // the target
  const GrnNetwork by_paper(g, paper), by_original(g, original);
  // Every ordered pair enters the maxima, so both rules see the same set of affinities.
  ASSERT_EQ(by_paper.max_enhancing_affinity(), by_original.max_enhancing_affinity());
  ASSERT_EQ(by_paper.max_inhibiting_affinity(), by_original.max_inhibiting_affinity());
  const int max_enh = by_paper.max_enhancing_affinity();
  const int max_inh = by_paper.max_inhibiting_affinity();
  EXPECT_DOUBLE_EQ(by_paper.enhancing_weight(0, 0), std::exp(0.75 * (32 - 10) - max_enh));
  EXPECT_DOUBLE_EQ(by_paper.inhibiting_weight(0, 0), std::exp(0.75 * (32 - 2) - max_inh));
  EXPECT_DOUBLE_EQ(by_original.enhancing_weight(0, 0), std::exp(0.75 * (32 - 4) - max_enh));
  EXPECT_DOUBLE_EQ(by_original.inhibiting_weight(0, 0), std::exp(0.75 * (32 - 18) - max_inh));
}

// The maxima run over every ordered pair, including those that get no weight. Base genome: every
// protein (0, 20, 20), so that every pair has u = 12; one protein then makes u = 32 reachable
// only through the kind of pair under test, while the pairs that do get a weight stay at most 22.
struct MaximumCase {
  const char* name;
  bool change_input;  // input c2 (not the first protein, to catch a maximum seeded with it), else
                      // output o0
  Protein changed;
};

TEST(GrnNetwork, AffinityMaximaIncludePairsWithoutAWeight) {
  const MaximumCase cases[] = {
      // c2 regulating itself: |10 - 10| = 0; c2 against others: |20 - 10| or |10 - 0|.
      {"input self-pair", true, {10, 10, 10}},
      // c2 as a target: its enh 0 against every id 0; c2 as a regulator: |20 - 5| = 15.
      {"input as target", true, {5, 0, 0}},
      // o0 as a regulator: every target's enh 20 against its id 20; as a target |10 - 0|,
      // and regulating itself |10 - 20|.
      {"output as regulator", false, {20, 10, 10}},
  };
  const double beta = 1.25;
  for (const MaximumCase& c : cases) {
    Genome g = uniform_genome(paper_grn(), {0, 20, 20}, {0, 20, 20}, 1, {0, 20, 20}, beta, 1);
    (c.change_input ? g.inputs[2] : g.outputs[0]) = c.changed;
    const GrnNetwork net(g, paper_grn());
    EXPECT_EQ(net.max_enhancing_affinity(), 32) << c.name;
    EXPECT_EQ(net.max_inhibiting_affinity(), 32) << c.name;
    // The largest affinity among weighted pairs is at most 22: a maximum over those alone would
    // be at most 22 and make this weight (u = 12, regulatory <- c1) e^10 larger or more.
    int weighted_max = 0;
    std::vector<Protein> regulators(g.inputs), targets(g.regulatory);
    regulators.insert(regulators.end(), g.regulatory.begin(), g.regulatory.end());
    targets.insert(targets.end(), g.outputs.begin(), g.outputs.end());
    for (const Protein& t : targets)
      for (const Protein& k : regulators)
        weighted_max = std::max(weighted_max, 32 - std::abs(t.enh - k.id));
    ASSERT_LE(weighted_max, 22) << c.name;
    EXPECT_DOUBLE_EQ(net.enhancing_weight(0, 1), std::exp(beta * 12 - 32)) << c.name;
  }
}

// ---- Dynamics against the reference. ----

TEST(GrnNetwork, StepMatchesTheLongDoubleReference) {
  for (const GrnParams& params : {paper_grn(), original_grn()})
    for (int regulatory : {0, 1, 5, 50})
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        const Genome g = random_test_genome(params, regulatory, seed);
        const GrnNetwork net(g, params);
        const ReferenceGrn ref(g, params);
        RandomStream random(seed, Purpose::test, 77);
        Eigen::VectorXd c = net.initial_concentrations();
        for (int step = 0; step < 20; ++step) {
          set_inputs(net, c, random);
          long double scale = 0;
          const ReferenceState expected = ref.step(reference_state(net, c), &scale);
          net.step_cell(c);
          const ReferenceState got = reference_state(net, c);
          // A double step rounds its weights (to 7e-15) and its sums of up to 60 terms, whose
          // size after normalisation is at most `scale`.
          const double tolerance = 5e-14 * (1.0 + static_cast<double>(scale));
          for (int r = 0; r < regulatory; ++r)
            ASSERT_NEAR(got.regulatory[r], expected.regulatory[r], tolerance)
                << "regulatory " << r << ", step " << step;
          for (int o = 0; o < kOutputs; ++o)
            ASSERT_NEAR(got.outputs[o], expected.outputs[o], tolerance)
                << "output " << o << ", step " << step;
        }
      }
}

TEST(GrnNetwork, RegulatoryAndOutputConcentrationsSumToOneAfterAStep) {
  for (const GrnParams& params : {paper_grn(), original_grn()})
    for (int regulatory : {0, 3, 50}) {
      const GrnNetwork net(random_test_genome(params, regulatory, 5), params);
      RandomStream random(5, Purpose::test, 78);
      Eigen::VectorXd c = net.initial_concentrations();
      for (int step = 0; step < 50; ++step) {
        set_inputs(net, c, random);
        net.step_cell(c);
        EXPECT_NEAR(target_sum(net, c), 1.0, 1e-14);
        EXPECT_GE(c.tail(net.target_count()).minCoeff(), 0.0);
      }
    }
}

TEST(GrnNetwork, InitialConcentrationsAreTheParameterAndTheBiasIsOne) {
  GrnParams params = original_grn();
  params.initial_concentration = 0.25;
  const GrnNetwork net(random_test_genome(params, 2, 9), params);
  const Eigen::VectorXd c = net.initial_concentrations();
  ASSERT_EQ(c.size(), 10 + 2 + kOutputs);
  for (int row = 0; row < c.size(); ++row)
    EXPECT_EQ(c[row], row == net.input_row(Input::bias) ? 1.0 : 0.25) << "row " << row;
  const Eigen::MatrixXd all = net.initial_concentrations(7);
  ASSERT_EQ(all.cols(), 7);
  for (int cell = 0; cell < 7; ++cell) EXPECT_EQ(all.col(cell), c);
}

TEST(GrnNetwork, RowLayoutIsInputsThenRegulatoryThenOutputs) {
  const GrnNetwork net(random_test_genome(paper_grn(), 4, 3), paper_grn());
  EXPECT_EQ(net.input_row(Input::c0), 0);
  EXPECT_EQ(net.input_row(Input::p), 8);
  EXPECT_EQ(net.regulatory_row(0), 9);
  EXPECT_EQ(net.output_row(Output::o0), 13);
  EXPECT_EQ(net.output_row(Output::pd), net.protein_count() - 1);
  EXPECT_EQ(net.regulator_count(), 13);
  EXPECT_EQ(net.target_count(), 17);
}

TEST(GrnNetwork, RejectsAGenomeWithTheWrongInputCount) {
  const Genome with_bias = random_test_genome(original_grn(), 1, 4);
  EXPECT_THROW((void)GrnNetwork(with_bias, paper_grn()), std::invalid_argument);
  Genome few_outputs = random_test_genome(paper_grn(), 1, 4);
  few_outputs.outputs.pop_back();
  EXPECT_THROW((void)GrnNetwork(few_outputs, paper_grn()), std::invalid_argument);
}

// ---- The batched step. ----

TEST(GrnNetwork, BatchedStepEqualsThePerCellStepBitForBit) {
  const int cells = 50;
  for (const GrnParams& params : {paper_grn(), original_grn()})
    for (int regulatory : {0, 1, 6, 50}) {
      const GrnNetwork net(random_test_genome(params, regulatory, 21), params);
      RandomStream random(21, Purpose::test, 79);
      Eigen::MatrixXd batch = net.initial_concentrations(cells);
      std::vector<Eigen::VectorXd> single(cells, net.initial_concentrations());
      for (int step = 0; step < 10; ++step) {
        for (int cell = 0; cell < cells; ++cell) {
          set_inputs(net, single[cell], random);
          batch.col(cell) = single[cell];
          net.step_cell(single[cell]);
        }
        net.step_cells(batch);
        for (int cell = 0; cell < cells; ++cell)
          for (int row = 0; row < net.protein_count(); ++row)
            ASSERT_EQ(batch(row, cell), single[cell][row])
                << "regulatory " << regulatory << ", step " << step << ", cell " << cell << ", row "
                << row;
      }
    }
}

TEST(GrnNetwork, BatchedStepOnLeadingColumnsLeavesTheOthersAlone) {
  // The world may keep spare columns beyond its live cells.
  const GrnNetwork net(random_test_genome(paper_grn(), 8, 22), paper_grn());
  RandomStream random(22, Purpose::test, 80);
  Eigen::MatrixXd storage = net.initial_concentrations(12);
  for (int cell = 0; cell < 12; ++cell) set_inputs(net, storage.col(cell), random);
  const Eigen::MatrixXd before = storage;
  net.step_cells(storage.leftCols(7));
  for (int cell = 0; cell < 7; ++cell) {
    Eigen::VectorXd expected = before.col(cell);
    net.step_cell(expected);
    EXPECT_EQ(storage.col(cell), expected) << "cell " << cell;
  }
  EXPECT_EQ(storage.rightCols(5), before.rightCols(5));
}

// ---- Random genomes. ----

TEST(RandomGenome, HasThePresetsShapeAndTagsInRange) {
  for (const GrnParams& params : {paper_grn(), original_grn()}) {
    std::vector<int> seen(params.precision + 1, 0);
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      RandomStream random(seed, Purpose::test);
      const Genome g = random_genome(params, RandomGenomeShape{3, 0.5, 2.0}, random);
      ASSERT_EQ(static_cast<int>(g.inputs.size()), params.bias_input ? 10 : 9);
      ASSERT_EQ(g.outputs.size(), static_cast<std::size_t>(kOutputs));
      ASSERT_EQ(g.regulatory.size(), 3u);
      EXPECT_GE(g.beta, 0.5);
      EXPECT_LT(g.beta, 2.0);
      EXPECT_GE(g.delta, 0.5);
      EXPECT_LT(g.delta, 2.0);
      for (const auto* list : {&g.inputs, &g.outputs, &g.regulatory})
        for (const Protein& p : *list)
          for (int tag : {p.id, p.enh, p.inh}) {
            ASSERT_GE(tag, 0);
            ASSERT_LE(tag, params.precision);
            ++seen[tag];
          }
    }
    // 50 genomes x 75 or 78 tags: every value of {0, ..., 32} comes up, the ends included.
    for (int tag = 0; tag <= params.precision; ++tag) EXPECT_GT(seen[tag], 0) << "tag " << tag;
  }
}

TEST(RandomGenome, IsAFunctionOfTheStream) {
  RandomStream a(3, Purpose::initial_population, 4), b(3, Purpose::initial_population, 4),
      c(3, Purpose::initial_population, 5);
  const Genome ga = random_genome(original_grn(), RandomGenomeShape{1, 0.5, 2.0}, a);
  EXPECT_EQ(ga, random_genome(original_grn(), RandomGenomeShape{1, 0.5, 2.0}, b));
  EXPECT_NE(ga, random_genome(original_grn(), RandomGenomeShape{1, 0.5, 2.0}, c));
}

TEST(RandomGenome, CoefficientsFollowTheShapesRange) {
  RandomStream random(8, Purpose::test);
  for (int i = 0; i < 200; ++i) {
    const Genome g = random_genome(paper_grn(), RandomGenomeShape{0, 1.0, 1.5}, random);
    EXPECT_TRUE(g.regulatory.empty());
    EXPECT_GE(g.beta, 1.0);
    EXPECT_LT(g.beta, 1.5);
    EXPECT_GE(g.delta, 1.0);
    EXPECT_LT(g.delta, 1.5);
  }
}

}  // namespace
}  // namespace benthic
