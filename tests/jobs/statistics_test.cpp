// The compare statistics equal scipy's on fixed data: the test computes both, scipy through
// Debian's /usr/bin/python3.
#include "jobs/analysis/statistics.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace benthic {
namespace {

std::string python(const std::string& program) {
  const std::string command = "/usr/bin/python3 -c '" + program + "'";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 256> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  return out;
}

std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (double x : v) s << x << ",";
  s << "]";
  return s.str();
}

const std::vector<double> kA{41.67, 52.3, 41.67, 88.1, 120.5, 41.67, 47.2, 300.0, 41.68, 63.0};
const std::vector<double> kB{41.67, 41.67, 10.2, 41.67, 55.0, 12.4, 41.67, 41.67, 20.0, 41.67};

TEST(Statistics, PairedTTestEqualsScipy) {
  const TestResult r = paired_t_test(kA, kB);
  std::istringstream in(python("from scipy import stats; r = stats.ttest_rel(" + list(kA) + "," +
                               list(kB) + "); print(repr(r.statistic), repr(r.pvalue))"));
  double t = 0, p = 0;
  ASSERT_TRUE(in >> t >> p) << "scipy unavailable";
  EXPECT_NEAR(r.statistic, t, 1e-12 * std::abs(t));
  EXPECT_NEAR(r.p_value, p, 1e-10);
}

TEST(Statistics, WelchTTestEqualsScipyOnSamplesOfDifferentSizes) {
  const std::vector<double> a(kA.begin(), kA.begin() + 7);
  double dof = 0;
  const TestResult r = welch_t_test(a, kB, dof);
  std::istringstream in(python("from scipy import stats; r = stats.ttest_ind(" + list(a) + "," +
                               list(kB) +
                               ", equal_var=False); print(repr(r.statistic), repr(r.pvalue))"));
  double t = 0, p = 0;
  ASSERT_TRUE(in >> t >> p) << "scipy unavailable";
  EXPECT_NEAR(r.statistic, t, 1e-12 * std::abs(t));
  EXPECT_NEAR(r.p_value, p, 1e-10);
  EXPECT_GT(dof, 6.0);
  EXPECT_LT(dof, 15.0);
  // No degrees of freedom: refused rather than a meaningless number.
  const std::vector<double> one{1.0}, same{2.0, 2.0};
  EXPECT_THROW(welch_t_test(one, kB, dof), std::invalid_argument);
  EXPECT_THROW(welch_t_test(same, same, dof), std::invalid_argument);
}

TEST(Statistics, MannWhitneyUEqualsScipyWithTies) {
  const TestResult r = mann_whitney_u(kA, kB);
  std::istringstream in(python("from scipy import stats; r = stats.mannwhitneyu(" + list(kA) + "," +
                               list(kB) +
                               ", alternative=\"two-sided\", method=\"asymptotic\"); "
                               "print(repr(r.statistic), repr(r.pvalue))"));
  double u = 0, p = 0;
  ASSERT_TRUE(in >> u >> p) << "scipy unavailable";
  EXPECT_DOUBLE_EQ(r.statistic, u);
  EXPECT_NEAR(r.p_value, p, 1e-12);
}

TEST(Statistics, StudentTailEqualsScipy) {
  for (double dof : {1.0, 3.0, 9.0, 30.0})
    for (double t : {0.1, 1.0, 2.5, 7.0}) {
      std::istringstream in(python("from scipy import stats; print(repr(2*stats.t.sf(" +
                                   std::to_string(t) + "," + std::to_string(dof) + ")))"));
      double p = 0;
      ASSERT_TRUE(in >> p);
      EXPECT_NEAR(student_t_two_sided(t, dof), p, 1e-12 + 1e-10 * p) << t << " " << dof;
    }
}

TEST(Statistics, VarghaDelaneyA12CountsWinsAndHalfTies) {
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(std::vector<double>{3, 4}, std::vector<double>{1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(std::vector<double>{1, 2}, std::vector<double>{1, 2}), 0.5);
  // A12 = U1 / (n1 n2).
  EXPECT_DOUBLE_EQ(vargha_delaney_a12(kA, kB), mann_whitney_u(kA, kB).statistic / 100.0);
}

TEST(Statistics, HolmAdjustmentEqualsTheStepDownRule) {
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
  const std::vector<double> adjusted = holm_adjust(p);
  // Sorted: 0.005*4 = 0.02, 0.01*3 = 0.03, 0.03*2 = 0.06, 0.04*1 -> max(0.06, 0.04) = 0.06.
  EXPECT_DOUBLE_EQ(adjusted[3], 0.02);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.03);
  EXPECT_DOUBLE_EQ(adjusted[2], 0.06);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.06);
}

TEST(Statistics, DegenerateSamples) {
  const std::vector<double> same{1, 2, 3};
  EXPECT_EQ(paired_t_test(same, same).p_value, 1.0);
  EXPECT_EQ(mann_whitney_u(std::vector<double>{5, 5}, std::vector<double>{5, 5}).p_value, 1.0);
  EXPECT_THROW(paired_t_test(same, std::vector<double>{1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace benthic
