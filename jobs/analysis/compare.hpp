// `benthic compare`: the paper's Figure 1 (median and quartiles over runs of the best survival per
// generation, per group) and Table 2 (pairwise tests between groups at one generation), from
// stored run files of any experiments. Groups are formed by jobs/analysis/run_groups.hpp: by default one
// per (experiment, condition).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "jobs/analysis/run_groups.hpp"
#include "jobs/analysis/stored_runs.hpp"

namespace benthic {

// One stored run's curves, as compare needs them.
struct RunCurve {
  std::vector<double> best;          // best survival per generation done
  std::vector<double> archive_size;  // per generation done
};

struct Comparison {
  std::vector<StoredRun> runs;
  std::vector<RunCurve> curves;  // runs[i]'s
  Grouping grouping;
};

// Reads every run file of the inputs (jobs/analysis/stored_runs.hpp) and groups them. Throws
// std::runtime_error naming the path when one is missing, damaged or not a run, and when the
// grouping is refused.
Comparison load_comparison(const std::vector<std::filesystem::path>& inputs,
                           const GroupingOptions& options);

struct QuartileRow {
  int generation = 0;
  std::size_t runs = 0;
  double q1 = 0, median = 0, q3 = 0;
};
// Per group, per generation reached by every run of the group.
std::vector<std::pair<std::string, std::vector<QuartileRow>>> survival_quartiles(
    const Comparison& comparison);

struct PairwiseTest {
  std::string a, b;  // group labels
  std::size_t n_a = 0, n_b = 0;
  double mean_a = 0, mean_b = 0, median_a = 0, median_b = 0;
  // Paired by seed when both groups hold the same seeds (paired Student t-test, the paper's);
  // otherwise Welch's unpaired t-test.
  bool paired = false;
  bool t_valid = false;  // false: no degrees of freedom (fewer than 2 runs, or no variance)
  double t = 0, t_dof = 0, t_p = 1, t_p_holm = 1;
  bool u_valid = false;                 // false: every value tied
  double u = 0, u_p = 1, u_p_holm = 1;  // Mann-Whitney U (always unpaired)
  double a12 = 0.5;                     // Vargha-Delaney effect size, P(a > b)
};
// Every pair of groups at `generation` (-1: the last generation every run reached). Holm's
// correction over the family of valid tests of each kind.
std::vector<PairwiseTest> pairwise_tests(const Comparison& comparison, int generation,
                                         int& used_generation);

// The report in Markdown: the grouping, warnings, Figure 1's table and Table 2.
std::string format_report(const Comparison& comparison, int generation);
// One tidy table each: group,<grouping keys>,generation,runs,q1,median,q3 and the tests.
std::string quartiles_csv(const Comparison& comparison);
std::string tests_csv(const Comparison& comparison, int generation);

// Everything a plotting script needs: groups (label, grouping values, run files, seeds), the
// generation of the tests and the tests. Written by --plot as DIR/<name>.json.
nlohmann::ordered_json comparison_json(const Comparison& comparison, int generation);

}  // namespace benthic
