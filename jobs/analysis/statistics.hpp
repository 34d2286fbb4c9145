// The statistics of `benthic compare` (the paper's Figure 1 and Table 2): quartiles over runs,
// the paired Student t-test the paper used, the Mann-Whitney U test with the Vargha-Delaney A12
// effect size, and Holm's correction of a family of p-values. Each matches scipy.stats (tested).
#pragma once

#include <span>
#include <vector>

namespace benthic {

struct TestResult {
  double statistic = 0;  // t, or U of the first sample
  double p_value = 1;    // two-sided
};

// Paired t-test of the differences a_i - b_i (scipy.stats.ttest_rel). Needs a.size() == b.size()
// >= 2; p = 1 (no evidence) when every difference is equal (zero variance).
TestResult paired_t_test(std::span<const double> a, std::span<const double> b);

// Welch's unpaired t-test (scipy.stats.ttest_ind(equal_var=False)), for samples that cannot be
// paired. Needs both sizes >= 2 and a non-zero variance in one of them (else there are no degrees
// of freedom): std::invalid_argument otherwise. `dof` receives the Welch-Satterthwaite degrees.
TestResult welch_t_test(std::span<const double> a, std::span<const double> b, double& dof);

// Mann-Whitney U, two-sided, normal approximation with tie correction and continuity
// correction (scipy.stats.mannwhitneyu(method="asymptotic")). U is the first sample's.
TestResult mann_whitney_u(std::span<const double> a, std::span<const double> b);

// Vargha and Delaney's A12: the probability that a value of `a` exceeds one of `b` (ties half).
double vargha_delaney_a12(std::span<const double> a, std::span<const double> b);

// Holm-Bonferroni adjusted p-values, in the order given (statsmodels' multipletests "holm").
std::vector<double> holm_adjust(std::span<const double> p_values);

// Two-sided p-value of Student's t with `dof` degrees of freedom.
double student_t_two_sided(double t, double dof);

}  // namespace benthic
