// `benthic compare`: the paper's Figure 1 (median and quartiles over runs of the best survival per
// generation, per condition) and Table 2 (pairwise tests between conditions at one generation),
// from stored run files.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace benthic {

// One stored run, as compare needs it.
struct RunCurve {
  std::filesystem::path file;
  std::string condition;
  std::uint64_t seed = 0;
  std::vector<double> best;          // best survival per generation done
  std::vector<double> archive_size;  // per generation done
  std::string world_json;            // the world part of the job, to check runs are comparable
};

// Reads every run file of the given experiment directories (their runs/*.h5) and run files.
// Throws std::runtime_error naming the path when one is missing, damaged or not a run.
std::vector<RunCurve> load_run_curves(const std::vector<std::filesystem::path>& inputs);

// The world keys whose values differ between runs (empty when all runs share one world).
std::vector<std::string> differing_world_keys(const std::vector<RunCurve>& runs);

struct QuartileRow {
  int generation = 0;
  std::size_t runs = 0;
  double q1 = 0, median = 0, q3 = 0;
};
// Per condition (in first-seen order), per generation reached by every run of the condition.
std::vector<std::pair<std::string, std::vector<QuartileRow>>> survival_quartiles(
    const std::vector<RunCurve>& runs);

struct PairwiseTest {
  std::string a, b;  // conditions
  std::size_t n_a = 0, n_b = 0;
  double mean_a = 0, mean_b = 0;
  double t = 0, t_p = 1, t_p_holm = 1;  // paired Student t-test (runs paired by seed order)
  bool t_valid = false;                 // false when the samples differ in size
  double u = 0, u_p = 1, u_p_holm = 1;  // Mann-Whitney U
  double a12 = 0.5;                     // Vargha-Delaney effect size, P(a > b)
};
// Every pair of conditions at `generation` (-1: the last generation every run reached).
std::vector<PairwiseTest> pairwise_tests(const std::vector<RunCurve>& runs, int generation,
                                         int& used_generation);

// The report: Markdown tables, or CSV sections.
std::string format_report(const std::vector<RunCurve>& runs, int generation, bool csv);

}  // namespace benthic
