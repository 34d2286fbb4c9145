#include "jobs/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "evo/generation_stats.hpp"
#include "io/experiment_file.hpp"
#include "io/run_file.hpp"
#include "io/store_error.hpp"
#include "jobs/statistics.hpp"

namespace benthic {
namespace {

// The world sections of a job's JSON (everything but evolution, novelty, experiment, output,
// guards): two runs are comparable when these agree.
nlohmann::json world_part(const std::string& job_json) {
  nlohmann::json job = nlohmann::json::parse(job_json);
  for (const char* key : {"evolution", "novelty", "experiment", "output", "guards"}) job.erase(key);
  return job;
}

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  } else {
    out[prefix] = j.dump();
  }
}

std::vector<std::filesystem::path> run_files_of(const std::filesystem::path& input) {
  namespace fs = std::filesystem;
  if (!fs::exists(input)) throw std::runtime_error(input.string() + ": no such file or directory");
  if (!fs::is_directory(input)) return {input};
  const fs::path runs = input / "runs";
  if (!fs::is_directory(runs))
    throw std::runtime_error(input.string() + ": not an experiment directory (no runs/ folder)");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(runs))
    if (entry.path().extension() == ".h5") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(runs.string() + ": holds no run file");
  return files;
}

std::vector<std::string> conditions_in_order(const std::vector<RunCurve>& runs) {
  std::vector<std::string> order;
  for (const RunCurve& r : runs)
    if (std::find(order.begin(), order.end(), r.condition) == order.end())
      order.push_back(r.condition);
  return order;
}

std::vector<const RunCurve*> runs_of(const std::vector<RunCurve>& runs,
                                     const std::string& condition) {
  std::vector<const RunCurve*> out;
  for (const RunCurve& r : runs)
    if (r.condition == condition) out.push_back(&r);
  std::sort(out.begin(), out.end(),
            [](const RunCurve* x, const RunCurve* y) { return x->seed < y->seed; });
  return out;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

}  // namespace

std::vector<RunCurve> load_run_curves(const std::vector<std::filesystem::path>& inputs) {
  std::vector<RunCurve> curves;
  for (const auto& input : inputs) {
    std::vector<std::pair<std::size_t, RunCurve>> of_input;  // by run index: the job's order
    // In an experiment directory, each run file must be the run experiment.h5 lists there, and
    // every run it lists must have its file.
    std::optional<ExperimentRecord> record;
    if (std::filesystem::is_directory(input) && std::filesystem::exists(input / "experiment.h5")) {
      record = read_experiment_file(input / "experiment.h5");
      for (const RunEntry& entry : record->runs)
        if (!std::filesystem::exists(input / entry.file))
          throw StoreError(input / entry.file, "",
                           "missing: experiment.h5 lists it for run " + entry.spec.name());
    }
    for (const auto& file : run_files_of(input)) {
      RunFile run = RunFile::open(file, h5::Access::read_only);
      const RunFileHeader header = run.header();
      if (record) {
        const std::string name = "runs/" + file.filename().string();
        const auto entry = std::find_if(record->runs.begin(), record->runs.end(),
                                        [&](const RunEntry& e) { return e.file == name; });
        if (entry == record->runs.end())
          throw StoreError(file, "",
                           "is not a run of the experiment (experiment.h5 lists no " + name +
                               "); move it out of " + input.string());
        const std::string mismatch =
            run_identity_mismatch(header, entry->spec, record->name, record->job_json);
        if (!mismatch.empty())
          throw StoreError(file, "", mismatch + "; put the run's own file back");
      }
      RunCurve c;
      c.file = file;
      c.condition = header.spec.condition;
      c.seed = header.spec.seed;
      for (const StatisticsRow& row : run.statistics()) {
        c.best.push_back(row.stats.best);
        c.archive_size.push_back(static_cast<double>(row.stats.archive_size));
      }
      c.world_json = world_part(header.job_json).dump();
      of_input.emplace_back(header.spec.index, std::move(c));
    }
    std::stable_sort(of_input.begin(), of_input.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto& [index, c] : of_input) curves.push_back(std::move(c));
  }
  return curves;
}

std::vector<std::string> differing_world_keys(const std::vector<RunCurve>& runs) {
  std::set<std::string> differing;
  if (runs.empty()) return {};
  std::map<std::string, std::string> first;
  flatten(nlohmann::json::parse(runs.front().world_json), "", first);
  for (const RunCurve& r : runs) {
    std::map<std::string, std::string> other;
    flatten(nlohmann::json::parse(r.world_json), "", other);
    for (const auto& [k, v] : first)
      if (!other.count(k) || other[k] != v) differing.insert(k);
    for (const auto& [k, v] : other)
      if (!first.count(k)) differing.insert(k);
  }
  return {differing.begin(), differing.end()};
}

std::vector<std::pair<std::string, std::vector<QuartileRow>>> survival_quartiles(
    const std::vector<RunCurve>& runs) {
  std::vector<std::pair<std::string, std::vector<QuartileRow>>> out;
  for (const std::string& condition : conditions_in_order(runs)) {
    const auto members = runs_of(runs, condition);
    std::size_t reached = SIZE_MAX;
    for (const RunCurve* r : members) reached = std::min(reached, r->best.size());
    std::vector<QuartileRow> rows;
    for (std::size_t g = 0; g < reached; ++g) {
      std::vector<double> values;
      for (const RunCurve* r : members) values.push_back(r->best[g]);
      std::sort(values.begin(), values.end());
      rows.push_back({static_cast<int>(g), values.size(), quantile(values, 0.25),
                      quantile(values, 0.5), quantile(values, 0.75)});
    }
    out.emplace_back(condition, std::move(rows));
  }
  return out;
}

std::vector<PairwiseTest> pairwise_tests(const std::vector<RunCurve>& runs, int generation,
                                         int& used_generation) {
  std::size_t reached = SIZE_MAX;
  for (const RunCurve& r : runs) reached = std::min(reached, r.best.size());
  if (runs.empty() || reached == 0) throw std::runtime_error("compare: no generation stored");
  if (generation >= static_cast<int>(reached))
    throw std::runtime_error("compare: generation " + std::to_string(generation) +
                             " is not reached by every run (they share 0.." +
                             std::to_string(reached - 1) + ")");
  used_generation = generation < 0 ? static_cast<int>(reached) - 1 : generation;
  const auto conditions = conditions_in_order(runs);
  auto sample = [&](const std::string& c) {
    std::vector<double> v;
    for (const RunCurve* r : runs_of(runs, c))
      v.push_back(r->best[static_cast<std::size_t>(used_generation)]);
    return v;
  };
  std::vector<PairwiseTest> tests;
  for (std::size_t i = 0; i < conditions.size(); ++i)
    for (std::size_t j = i + 1; j < conditions.size(); ++j) {
      const auto a = sample(conditions[i]), b = sample(conditions[j]);
      PairwiseTest t;
      t.a = conditions[i], t.b = conditions[j], t.n_a = a.size(), t.n_b = b.size();
      for (double x : a) t.mean_a += x / static_cast<double>(a.size());
      for (double x : b) t.mean_b += x / static_cast<double>(b.size());
      if (a.size() == b.size() && a.size() >= 2) {
        const TestResult r = paired_t_test(a, b);
        t.t = r.statistic, t.t_p = r.p_value, t.t_valid = true;
      }
      const TestResult u = mann_whitney_u(a, b);
      t.u = u.statistic, t.u_p = u.p_value;
      t.a12 = vargha_delaney_a12(a, b);
      tests.push_back(t);
    }
  std::vector<double> tp, up;
  for (const auto& t : tests) tp.push_back(t.t_p), up.push_back(t.u_p);
  const auto tp_holm = holm_adjust(tp), up_holm = holm_adjust(up);
  for (std::size_t k = 0; k < tests.size(); ++k)
    tests[k].t_p_holm = tp_holm[k], tests[k].u_p_holm = up_holm[k];
  return tests;
}

std::string format_report(const std::vector<RunCurve>& runs, int generation, bool csv) {
  std::ostringstream out;
  const auto quartiles = survival_quartiles(runs);
  if (csv) {
    out << "condition,generation,runs,q1,median,q3\n";
    for (const auto& [condition, rows] : quartiles)
      for (const auto& r : rows)
        out << condition << ',' << r.generation << ',' << r.runs << ',' << r.q1 << ',' << r.median
            << ',' << r.q3 << '\n';
  } else {
    out << "## Best survival per generation (median [q1, q3] over runs)\n\n";
    out << "| generation |";
    for (const auto& [condition, rows] : quartiles)
      out << ' ' << condition << " (n=" << (rows.empty() ? 0 : rows.front().runs) << ") |";
    out << "\n|---|";
    for (std::size_t k = 0; k < quartiles.size(); ++k) out << "---|";
    out << '\n';
    std::size_t longest = 0;
    for (const auto& q : quartiles) longest = std::max(longest, q.second.size());
    for (std::size_t g = 0; g < longest; ++g) {
      out << "| " << g << " |";
      for (const auto& [condition, rows] : quartiles) {
        if (g < rows.size())
          out << ' ' << number(rows[g].median) << " [" << number(rows[g].q1) << ", "
              << number(rows[g].q3) << "] |";
        else
          out << " |";
      }
      out << '\n';
    }
  }
  if (quartiles.size() < 2) return out.str();
  int used = 0;
  const auto tests = pairwise_tests(runs, generation, used);
  if (csv) {
    out << "\na,b,generation,n_a,n_b,mean_a,mean_b,t,t_p,t_p_holm,u,u_p,u_p_holm,a12\n";
    for (const auto& t : tests)
      out << t.a << ',' << t.b << ',' << used << ',' << t.n_a << ',' << t.n_b << ',' << t.mean_a
          << ',' << t.mean_b << ',' << (t.t_valid ? number(t.t) : "") << ','
          << (t.t_valid ? number(t.t_p) : "") << ',' << (t.t_valid ? number(t.t_p_holm) : "") << ','
          << t.u << ',' << t.u_p << ',' << t.u_p_holm << ',' << t.a12 << '\n';
  } else {
    out << "\n## Pairwise tests at generation " << used
        << " (best survival; Holm-corrected p-values)\n\n"
           "| a | b | mean a | mean b | paired t | p (Holm) | U | p (Holm) | A12 |\n"
           "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& t : tests)
      out << "| " << t.a << " | " << t.b << " | " << number(t.mean_a) << " | " << number(t.mean_b)
          << " | " << (t.t_valid ? number(t.t) : "n/a") << " | "
          << (t.t_valid ? number(t.t_p_holm) : "n/a") << " | " << number(t.u) << " | "
          << number(t.u_p_holm) << " | " << number(t.a12) << " |\n";
  }
  return out.str();
}

}  // namespace benthic
