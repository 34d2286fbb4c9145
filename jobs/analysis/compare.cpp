#include "jobs/analysis/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "evo/generation_stats.hpp"
#include "io/store/run_file.hpp"
#include "jobs/analysis/statistics.hpp"

namespace benthic {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

std::string p_value(double p) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, p < 0.001 ? "%.2e" : "%.3f", p);
  return buffer;
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

double mean_of(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : quantile(v, 0.5);
}

std::size_t common_generations(const Comparison& c) {
  std::size_t reached = SIZE_MAX;
  for (const RunCurve& r : c.curves) reached = std::min(reached, r.best.size());
  return c.curves.empty() ? 0 : reached;
}

std::vector<std::uint64_t> seeds_of(const Comparison& c, const RunGroup& g) {
  std::vector<std::uint64_t> seeds;
  for (std::size_t i : g.members) seeds.push_back(c.runs[i].seed);
  return seeds;  // sorted: members are by seed
}

bool pairable(const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
  return a == b && std::adjacent_find(a.begin(), a.end()) == a.end();
}

// A group's value of a key ("0.5"; "0.5, 0.75" when its runs differ, with --allow-differences).
std::string between_value(const Comparison& c, const RunGroup& g, const std::string& key) {
  std::vector<std::string> values;
  for (std::size_t i : g.members) {
    const auto found = c.runs[i].keys.find(key);
    const std::string v = found == c.runs[i].keys.end() ? "-" : found->second;
    if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  std::string text;
  for (const std::string& v : values) {
    if (!text.empty()) text += ", ";
    text += v;
  }
  return text;
}

}  // namespace

Comparison load_comparison(const std::vector<std::filesystem::path>& inputs,
                           const GroupingOptions& options) {
  Comparison c;
  c.runs = select_runs(load_stored_runs(inputs), options.where);
  for (const StoredRun& r : c.runs) {
    const RunFile run =
        RunFile::open(MirroredRunFile(r.file).readable_copy(), h5::Access::read_only);
    RunCurve curve;
    for (const StatisticsRow& row : run.statistics()) {
      curve.best.push_back(row.stats.best);
      curve.archive_size.push_back(static_cast<double>(row.stats.archive_size));
    }
    c.curves.push_back(std::move(curve));
  }
  c.grouping = group_runs(c.runs, options);
  return c;
}

std::vector<std::pair<std::string, std::vector<QuartileRow>>> survival_quartiles(
    const Comparison& c) {
  std::vector<std::pair<std::string, std::vector<QuartileRow>>> out;
  for (const RunGroup& g : c.grouping.groups) {
    std::size_t reached = SIZE_MAX;
    for (std::size_t i : g.members) reached = std::min(reached, c.curves[i].best.size());
    std::vector<QuartileRow> rows;
    for (std::size_t gen = 0; gen < reached; ++gen) {
      std::vector<double> values;
      for (std::size_t i : g.members) values.push_back(c.curves[i].best[gen]);
      std::sort(values.begin(), values.end());
      rows.push_back({static_cast<int>(gen), values.size(), quantile(values, 0.25),
                      quantile(values, 0.5), quantile(values, 0.75)});
    }
    out.emplace_back(g.label, std::move(rows));
  }
  return out;
}

std::vector<PairwiseTest> pairwise_tests(const Comparison& c, int generation,
                                         int& used_generation) {
  const std::size_t reached = common_generations(c);
  if (reached == 0) throw std::runtime_error("compare: no generation stored");
  if (generation >= static_cast<int>(reached))
    throw std::runtime_error("compare: generation " + std::to_string(generation) +
                             " is not reached by every run (they share 0.." +
                             std::to_string(reached - 1) + ")");
  used_generation = generation < 0 ? static_cast<int>(reached) - 1 : generation;
  const auto gen = static_cast<std::size_t>(used_generation);
  auto sample = [&](const RunGroup& g) {
    std::vector<double> v;
    for (std::size_t i : g.members) v.push_back(c.curves[i].best[gen]);
    return v;
  };
  const auto& groups = c.grouping.groups;
  std::vector<PairwiseTest> tests;
  for (std::size_t i = 0; i < groups.size(); ++i)
    for (std::size_t j = i + 1; j < groups.size(); ++j) {
      const auto a = sample(groups[i]), b = sample(groups[j]);
      PairwiseTest t;
      t.a = groups[i].label, t.b = groups[j].label, t.n_a = a.size(), t.n_b = b.size();
      t.mean_a = mean_of(a), t.mean_b = mean_of(b);
      t.median_a = median_of(a), t.median_b = median_of(b);
      t.paired = pairable(seeds_of(c, groups[i]), seeds_of(c, groups[j]));
      if (t.paired) {
        bool varies = false;
        for (std::size_t k = 1; k < a.size(); ++k) varies = varies || a[k] - b[k] != a[0] - b[0];
        if (a.size() >= 2 && varies) {
          const TestResult r = paired_t_test(a, b);
          t.t = r.statistic, t.t_p = r.p_value, t.t_dof = static_cast<double>(a.size() - 1);
          t.t_valid = true;
        }
      } else {
        // Exactly equal values have no variance, whatever rounding makes of their mean.
        auto constant = [](const std::vector<double>& v) {
          return std::adjacent_find(v.begin(), v.end(), std::not_equal_to<>()) == v.end();
        };
        if (a.size() >= 2 && b.size() >= 2 && !(constant(a) && constant(b))) {
          const TestResult r = welch_t_test(a, b, t.t_dof);
          t.t = r.statistic, t.t_p = r.p_value, t.t_valid = true;
        }
      }
      std::vector<double> both(a);
      both.insert(both.end(), b.begin(), b.end());
      t.u_valid = std::adjacent_find(both.begin(), both.end(), std::not_equal_to<>()) != both.end();
      if (t.u_valid) {
        const TestResult u = mann_whitney_u(a, b);
        t.u = u.statistic, t.u_p = u.p_value;
      }
      t.a12 = vargha_delaney_a12(a, b);
      tests.push_back(t);
    }
  // Holm over the valid tests of each kind.
  auto adjust = [&](bool PairwiseTest::*valid, double PairwiseTest::*p, double PairwiseTest::*out) {
    std::vector<double> ps;
    std::vector<std::size_t> where;
    for (std::size_t k = 0; k < tests.size(); ++k)
      if (tests[k].*valid) ps.push_back(tests[k].*p), where.push_back(k);
    const auto adjusted = holm_adjust(ps);
    for (std::size_t k = 0; k < where.size(); ++k) tests[where[k]].*out = adjusted[k];
  };
  adjust(&PairwiseTest::t_valid, &PairwiseTest::t_p, &PairwiseTest::t_p_holm);
  adjust(&PairwiseTest::u_valid, &PairwiseTest::u_p, &PairwiseTest::u_p_holm);
  return tests;
}

std::string format_report(const Comparison& c, int generation) {
  std::ostringstream out;
  const Grouping& grouping = c.grouping;
  // The keys whose values differ between groups, each group's value beside it.
  out << "## Groups\n\n| group | runs | seeds |";
  for (const std::string& key : grouping.between) out << ' ' << key << " |";
  out << " experiment directories |\n|---|---|---|";
  for (std::size_t k = 0; k < grouping.between.size(); ++k) out << "---|";
  out << "---|\n";
  for (const RunGroup& g : grouping.groups) {
    std::set<std::string> directories;
    for (std::size_t i : g.members) {
      const StoredRun& r = c.runs[i];
      directories.insert(r.experiment_directory.empty() ? r.file.string()
                                                        : r.experiment_directory.string());
    }
    std::string seeds, dirs;
    for (std::uint64_t s : seeds_of(c, g)) {
      if (!seeds.empty()) seeds += ' ';
      seeds += std::to_string(s);
    }
    if (directories.size() > 3) {
      // An array job's DIR/task-*: their common parent and how many.
      std::filesystem::path common = *directories.begin();
      common = common.parent_path();
      for (const std::string& d : directories)
        while (!common.empty() && std::string(d).rfind(common.string() + "/", 0) != 0)
          common = common.parent_path();
      dirs = (common.empty() ? std::string(".") : common.string()) + "/... (" +
             std::to_string(directories.size()) + " directories)";
    } else {
      for (const std::string& d : directories) {
        if (!dirs.empty()) dirs += ", ";
        dirs += d;
      }
    }
    out << "| " << g.label << " | " << g.members.size() << " | " << seeds << " | ";
    for (const std::string& key : grouping.between) out << between_value(c, g, key) << " | ";
    out << dirs << " |\n";
  }
  out << "\nGrouped by ";
  for (std::size_t k = 0; k < grouping.keys.size(); ++k) out << (k ? ", " : "") << grouping.keys[k];
  out << ".";
  if (!grouping.between.empty()) {
    out << " The groups' jobs differ in:";
    for (const std::string& key : grouping.between) out << ' ' << key;
    out << '.';
  }
  out << '\n';
  for (const std::string& w : grouping.warnings) out << "\nWarning: " << w << '\n';

  const auto quartiles = survival_quartiles(c);
  out << "\n## Best survival per generation (median [q1, q3] over runs)\n\n";
  out << "| generation |";
  for (const auto& [label, rows] : quartiles)
    out << ' ' << label << " (n=" << (rows.empty() ? 0 : rows.front().runs) << ") |";
  out << "\n|---|";
  for (std::size_t k = 0; k < quartiles.size(); ++k) out << "---|";
  out << '\n';
  std::size_t longest = 0;
  for (const auto& q : quartiles) longest = std::max(longest, q.second.size());
  for (std::size_t g = 0; g < longest; ++g) {
    out << "| " << g << " |";
    for (const auto& [label, rows] : quartiles) {
      if (g < rows.size())
        out << ' ' << number(rows[g].median) << " [" << number(rows[g].q1) << ", "
            << number(rows[g].q3) << "] |";
      else
        out << " |";
    }
    out << '\n';
  }
  if (quartiles.size() < 2) return out.str();
  int used = 0;
  const auto tests = pairwise_tests(c, generation, used);
  out << "\n## Pairwise tests at generation " << used
      << " (best survival; p-values Holm-corrected over the table)\n\n"
         "| a | b | n a | n b | median a | median b | t-test | t | df | p (Holm) | U | p (Holm) "
         "| A12 |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : tests) {
    out << "| " << t.a << " | " << t.b << " | " << t.n_a << " | " << t.n_b << " | "
        << number(t.median_a) << " | " << number(t.median_b) << " | "
        << (t.paired ? "paired by seed" : "Welch, unpaired") << " | ";
    if (t.t_valid)
      out << number(t.t) << " | " << number(t.t_dof) << " | " << p_value(t.t_p_holm) << " | ";
    else
      out << "not tested | | | ";
    if (t.u_valid)
      out << number(t.u) << " | " << p_value(t.u_p_holm) << " | ";
    else
      out << "not tested | | ";
    out << number(t.a12) << " |\n";
  }
  bool untested = false;
  for (const auto& t : tests) untested = untested || !t.t_valid || !t.u_valid;
  out << "\nt-tests are paired by seed when both groups hold the same seeds, Welch's unpaired "
         "test otherwise; Mann-Whitney U is unpaired. A12: P(a > b), ties counted half.";
  if (untested)
    out << " \"not tested\": no degrees of freedom (fewer than 2 runs, or no variance) or "
           "every value tied.";
  out << '\n';
  return out.str();
}

std::string quartiles_csv(const Comparison& c) {
  std::ostringstream out;
  out << "group";
  for (const std::string& k : c.grouping.keys) out << ',' << field(k);
  out << ",generation,runs,q1,median,q3\n";
  const auto quartiles = survival_quartiles(c);
  for (std::size_t gi = 0; gi < quartiles.size(); ++gi) {
    const RunGroup& g = c.grouping.groups[gi];
    for (const auto& r : quartiles[gi].second) {
      out << field(g.label);
      for (const auto& [k, v] : g.values) out << ',' << field(v);
      out << ',' << r.generation << ',' << r.runs << ',' << exact_number(r.q1) << ','
          << exact_number(r.median) << ',' << exact_number(r.q3) << '\n';
    }
  }
  return out.str();
}

std::string tests_csv(const Comparison& c, int generation) {
  std::ostringstream out;
  out << "a,b,generation,n_a,n_b,mean_a,mean_b,median_a,median_b,t_test,t,t_dof,t_p,t_p_holm,u,"
         "u_p,u_p_holm,a12\n";
  if (c.grouping.groups.size() < 2) return out.str();
  int used = 0;
  for (const auto& t : pairwise_tests(c, generation, used)) {
    out << field(t.a) << ',' << field(t.b) << ',' << used << ',' << t.n_a << ',' << t.n_b << ','
        << exact_number(t.mean_a) << ',' << exact_number(t.mean_b) << ','
        << exact_number(t.median_a) << ',' << exact_number(t.median_b) << ','
        << (t.paired ? "paired" : "welch") << ',';
    if (t.t_valid)
      out << exact_number(t.t) << ',' << exact_number(t.t_dof) << ',' << exact_number(t.t_p) << ','
          << exact_number(t.t_p_holm) << ',';
    else
      out << ",,,,";
    if (t.u_valid)
      out << exact_number(t.u) << ',' << exact_number(t.u_p) << ',' << exact_number(t.u_p_holm)
          << ',';
    else
      out << ",,,";
    out << exact_number(t.a12) << '\n';
  }
  return out.str();
}

nlohmann::ordered_json comparison_json(const Comparison& c, int generation) {
  nlohmann::ordered_json j;
  j["grouped_by"] = c.grouping.keys;
  j["between"] = c.grouping.between;
  j["warnings"] = c.grouping.warnings;
  j["groups"] = nlohmann::ordered_json::array();
  for (const RunGroup& g : c.grouping.groups) {
    nlohmann::ordered_json group;
    group["label"] = g.label;
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const auto& [k, v] : g.values) values[k] = v;
    group["values"] = values;
    std::set<std::string> conditions;
    group["runs"] = nlohmann::ordered_json::array();
    for (std::size_t i : g.members) {
      const StoredRun& r = c.runs[i];
      conditions.insert(r.condition);
      group["runs"].push_back({{"file", std::filesystem::absolute(r.file).string()},
                               {"experiment", r.experiment},
                               {"condition", r.condition},
                               {"seed", r.seed},
                               {"generations_done", r.generations_done}});
    }
    group["condition"] = conditions.size() == 1 ? *conditions.begin() : "";
    nlohmann::ordered_json between = nlohmann::ordered_json::object();
    for (const std::string& key : c.grouping.between) between[key] = between_value(c, g, key);
    group["between"] = between;
    j["groups"].push_back(group);
  }
  if (c.grouping.groups.size() >= 2) {
    int used = 0;
    const auto tests = pairwise_tests(c, generation, used);
    j["generation"] = used;
    j["tests"] = nlohmann::ordered_json::array();
    for (const auto& t : tests) {
      nlohmann::ordered_json test{{"a", t.a},
                                  {"b", t.b},
                                  {"n_a", t.n_a},
                                  {"n_b", t.n_b},
                                  {"paired", t.paired},
                                  {"t_valid", t.t_valid},
                                  {"u_valid", t.u_valid},
                                  {"a12", t.a12}};
      if (t.t_valid)
        test["t"] = t.t, test["t_dof"] = t.t_dof, test["t_p"] = t.t_p,
        test["t_p_holm"] = t.t_p_holm;
      if (t.u_valid) test["u"] = t.u, test["u_p"] = t.u_p, test["u_p_holm"] = t.u_p_holm;
      j["tests"].push_back(test);
    }
  } else {
    const std::size_t reached = common_generations(c);
    j["generation"] =
        reached == 0 ? -1 : (generation < 0 ? static_cast<int>(reached) - 1 : generation);
    j["tests"] = nlohmann::ordered_json::array();
  }
  return j;
}

}  // namespace benthic
