// `benthic export`: the stored results of any experiments as one tidy (long-format) table, one
// header and one row per observation, for pandas.read_csv / R's read.csv / a JSON-lines reader.
//
//   runs         one row per run: identity, generations done, final best, every job key
//   generations  one row per (run, generation): the statistics table
//   individuals  one row per (run, generation, individual): lineage, results, named descriptor
//   archive      one row per (run, archive entry): its generation, genome and named descriptor
//
// Every row starts with experiment, directory, run, condition, seed and the job keys whose values
// differ between the exported runs (the grouping keys), plus any asked for. Doubles are written
// as the shortest text that reads back to the same bits; CSV quotes fields per RFC 4180.
// Descriptor columns are named by io/store/descriptor_names.hpp (nm0_survival, ...); tables with runs
// of several descriptors hold the union, empty where a run has no such value.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "jobs/analysis/stored_runs.hpp"

namespace benthic {

enum class ExportWhat { runs, generations, individuals, archive };
enum class ExportFormat { csv, jsonl };

struct ExportOptions {
  ExportWhat what = ExportWhat::generations;
  ExportFormat format = ExportFormat::csv;
  std::vector<std::string> keys;  // more job keys as columns
};

// Writes the table; returns the number of rows written.
std::size_t export_table(const std::vector<StoredRun>& runs, const ExportOptions& options,
                         std::ostream& out);

}  // namespace benthic
