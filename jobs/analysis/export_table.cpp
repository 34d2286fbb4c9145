#include "jobs/analysis/export_table.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <variant>

#include "evo/individual.hpp"
#include "io/store/descriptor_names.hpp"
#include "io/store/run_file.hpp"

namespace benthic {
namespace {

using Json = nlohmann::ordered_json;

// A cell: nothing, text, an integer or a double.
using Cell = std::variant<std::monostate, std::string, std::int64_t, std::uint64_t, double, Json>;

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

class TableWriter {
 public:
  TableWriter(std::ostream& out, ExportFormat format, std::vector<std::string> header)
      : out_(out), format_(format), header_(std::move(header)) {
    if (format_ == ExportFormat::csv) {
      for (std::size_t i = 0; i < header_.size(); ++i)
        out_ << (i ? "," : "") << csv_field(header_[i]);
      out_ << '\n';
    }
  }

  void row(const std::vector<Cell>& cells) {
    if (format_ == ExportFormat::csv) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) out_ << ',';
        out_ << csv_text(cells[i]);
      }
      out_ << '\n';
    } else {
      Json j = Json::object();
      for (std::size_t i = 0; i < cells.size(); ++i) j[header_[i]] = json_value(cells[i]);
      out_ << j.dump() << '\n';
    }
    ++rows_;
  }
  std::size_t rows() const { return rows_; }

 private:
  static std::string csv_text(const Cell& cell) {
    return std::visit(
        [](const auto& v) -> std::string {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::monostate>)
            return "";
          else if constexpr (std::is_same_v<T, std::string>)
            return csv_field(v);
          else if constexpr (std::is_same_v<T, double>)
            return exact_number(v);
          else if constexpr (std::is_same_v<T, Json>)
            return csv_field(v.is_string()         ? v.template get<std::string>()
                             : v.is_number_float() ? exact_number(v.template get<double>())
                                                   : v.dump());
          else
            return std::to_string(v);
        },
        cell);
  }
  static Json json_value(const Cell& cell) {
    return std::visit(
        [](const auto& v) -> Json {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::monostate>)
            return nullptr;
          else
            return Json(v);
        },
        cell);
  }

  std::ostream& out_;
  ExportFormat format_;
  std::vector<std::string> header_;
  std::size_t rows_ = 0;
};

Json job_value(const StoredRun& run, const std::string& key) {
  const Json job = Json::parse(run.job_json);
  std::string pointer = "/" + key;
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  const Json::json_pointer p(pointer);
  if (!job.contains(p)) return nullptr;
  return job.at(p);
}

// The identity columns and their values for a run.
struct Identity {
  std::vector<std::string> keys;  // job keys as columns

  std::vector<std::string> header() const {
    std::vector<std::string> h{"experiment", "directory", "run", "condition", "seed"};
    h.insert(h.end(), keys.begin(), keys.end());
    return h;
  }
  std::vector<Cell> cells(const StoredRun& r) const {
    std::vector<Cell> c{r.experiment, r.experiment_directory.string(), r.name(), r.condition,
                        r.seed};
    for (const std::string& k : keys) {
      const Json v = job_value(r, k);
      c.push_back(v.is_null() ? Cell{} : Cell{v});
    }
    return c;
  }
};

// The union of the runs' descriptor names, in order of first appearance.
std::vector<std::string> descriptor_columns(const std::vector<StoredRun>& runs) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const StoredRun& r : runs)
    for (const std::string& n : descriptor_names(r.condition, r.descriptor_dimension))
      if (seen.insert(n).second) names.push_back(n);
  return names;
}

// Where each of a run's descriptor values goes among the columns.
std::vector<std::size_t> descriptor_slots(const StoredRun& r, const std::vector<std::string>& all) {
  std::vector<std::size_t> slots;
  for (const std::string& n : descriptor_names(r.condition, r.descriptor_dimension))
    slots.push_back(static_cast<std::size_t>(std::find(all.begin(), all.end(), n) - all.begin()));
  return slots;
}

void append_descriptor(std::vector<Cell>& row, std::span<const double> values,
                       const std::vector<std::size_t>& slots, std::size_t columns) {
  std::vector<Cell> cells(columns);
  for (std::size_t i = 0; i < values.size() && i < slots.size(); ++i) cells[slots[i]] = values[i];
  row.insert(row.end(), cells.begin(), cells.end());
}

RunFile open_run(const StoredRun& r) {
  return RunFile::open(MirroredRunFile(r.file).readable_copy(), h5::Access::read_only);
}

}  // namespace

std::size_t export_table(const std::vector<StoredRun>& runs, const ExportOptions& options,
                         std::ostream& out) {
  std::vector<const StoredRun*> all;
  for (const StoredRun& r : runs) all.push_back(&r);
  Identity identity;
  identity.keys = differing_keys(all);
  for (const std::string& k : options.keys) {
    if (!runs.empty()) (void)key_value(runs.front(), k);  // an unknown key is an error
    if (std::find(identity.keys.begin(), identity.keys.end(), k) == identity.keys.end() &&
        k != "experiment" && k != "condition" && k != "seed" && k != "directory")
      identity.keys.push_back(k);
  }
  std::vector<std::string> header = identity.header();

  switch (options.what) {
    case ExportWhat::runs: {
      std::set<std::string> keys;
      for (const StoredRun& r : runs)
        for (const auto& [k, v] : r.keys) keys.insert(k);
      header = {"experiment",       "directory",  "run",
                "condition",        "seed",       "file",
                "run_index",        "descriptor", "descriptor_dimension",
                "generations_done", "final_best"};
      header.insert(header.end(), keys.begin(), keys.end());
      TableWriter w(out, options.format, header);
      for (const StoredRun& r : runs) {
        const std::vector<StatisticsRow> stats = open_run(r).statistics();
        std::vector<Cell> row{r.experiment,
                              r.experiment_directory.string(),
                              r.name(),
                              r.condition,
                              r.seed,
                              r.file.string(),
                              r.index,
                              stored_descriptor_of(r.condition),
                              static_cast<std::uint64_t>(r.descriptor_dimension),
                              static_cast<std::int64_t>(r.generations_done)};
        row.push_back(stats.empty() ? Cell{} : Cell{stats.back().stats.best});
        for (const std::string& k : keys) {
          const Json v = job_value(r, k);
          row.push_back(v.is_null() ? Cell{} : Cell{v});
        }
        w.row(row);
      }
      return w.rows();
    }
    case ExportWhat::generations: {
      for (const char* c :
           {"generation", "best", "q1", "median", "q3", "mean", "archive_size", "archive_added",
            "evaluated", "reused", "failed", "evaluation_seconds", "wall_seconds"})
        header.push_back(c);
      TableWriter w(out, options.format, header);
      for (const StoredRun& r : runs)
        for (const StatisticsRow& s : open_run(r).statistics()) {
          std::vector<Cell> row = identity.cells(r);
          const GenerationStats& g = s.stats;
          for (Cell c : std::initializer_list<Cell>{static_cast<std::int64_t>(g.generation), g.best,
                                                    g.q1, g.median, g.q3, g.mean, g.archive_size,
                                                    g.archive_added, g.evaluated, g.reused,
                                                    g.failed, g.evaluation_seconds, s.wall_seconds})
            row.push_back(c);
          w.row(row);
        }
      return w.rows();
    }
    case ExportWhat::individuals: {
      const std::vector<std::string> descriptors = descriptor_columns(runs);
      for (const char* c : {"generation", "position", "id", "parent_1", "parent_2", "operator",
                            "needs_evaluation", "result_source", "survival", "novelty", "failed",
                            "failure_reason", "seconds", "beta", "delta", "proteins", "regulatory"})
        header.push_back(c);
      header.insert(header.end(), descriptors.begin(), descriptors.end());
      TableWriter w(out, options.format, header);
      for (const StoredRun& r : runs) {
        const RunFile file = open_run(r);
        const auto slots = descriptor_slots(r, descriptors);
        file.for_each_generation([&](int g, const std::vector<Individual>& population) {
          for (std::size_t k = 0; k < population.size(); ++k) {
            const Individual& ind = population[k];
            std::vector<Cell> row = identity.cells(r);
            const auto parent = [&](std::size_t i) -> std::uint64_t {
              return i < ind.parents.size() ? value_of(ind.parents[i]) : 0;
            };
            const Evaluation& e = ind.evaluation;
            for (Cell c : std::initializer_list<Cell>{
                     static_cast<std::int64_t>(g), static_cast<std::uint64_t>(k), value_of(ind.id),
                     parent(0), parent(1), std::string(enum_name(ind.made_by)),
                     static_cast<std::int64_t>(ind.needs_evaluation), value_of(ind.result_source),
                     e.survival, ind.novelty, static_cast<std::int64_t>(e.failed), e.failure_reason,
                     e.seconds, ind.genome.beta, ind.genome.delta,
                     static_cast<std::uint64_t>(ind.genome.protein_count()),
                     static_cast<std::uint64_t>(ind.genome.regulatory.size())})
              row.push_back(c);
            append_descriptor(row, e.descriptor, slots, descriptors.size());
            w.row(row);
          }
        });
      }
      return w.rows();
    }
    case ExportWhat::archive: {
      const std::vector<std::string> descriptors = descriptor_columns(runs);
      for (const char* c : {"entry", "generation", "genome"}) header.push_back(c);
      header.insert(header.end(), descriptors.begin(), descriptors.end());
      TableWriter w(out, options.format, header);
      for (const StoredRun& r : runs) {
        const NoveltyArchive archive = open_run(r).archive();
        const auto slots = descriptor_slots(r, descriptors);
        for (std::size_t i = 0; i < archive.size(); ++i) {
          const ArchiveEntry e = archive.entry(i);
          std::vector<Cell> row = identity.cells(r);
          for (Cell c : std::initializer_list<Cell>{static_cast<std::uint64_t>(i),
                                                    static_cast<std::int64_t>(e.generation),
                                                    value_of(e.genome)})
            row.push_back(c);
          append_descriptor(row, e.descriptor, slots, descriptors.size());
          w.row(row);
        }
      }
      return w.rows();
    }
  }
  return 0;
}

}  // namespace benthic
