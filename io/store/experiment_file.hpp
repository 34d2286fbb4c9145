// The experiment file (`DIR/experiment.h5`): the resolved job as JSON, who made it, and a table
// of the runs (index, condition, seed, file, status, generations done). It is small and is
// rewritten whole, crash-safely (h5/atomic_file.hpp), whenever a run advances, so a reader
// always finds a complete file. docs/hdf5-schema.md describes it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/param_info.hpp"
#include "evo/run.hpp"
#include "io/h5/provenance.hpp"

namespace benthic {

inline constexpr const char* kExperimentSchema = "benthic-experiment";
inline constexpr int kExperimentSchemaVersion = 1;

// `stopped`: the job was asked to stop (a signal) before the run finished; `running` in a file
// no process is writing means the job was killed. Either way `benthic resume` continues it.
enum class RunStatus { running, finished, stopped };
inline constexpr EnumNames<RunStatus, 3> enum_names(RunStatus) {
  return {{{"running", RunStatus::running},
           {"finished", RunStatus::finished},
           {"stopped", RunStatus::stopped}}};
}

struct RunEntry {
  RunSpec spec;
  std::string file;  // relative to the experiment's directory: runs/<name>.h5
  RunStatus status = RunStatus::running;
  int generations_done = 0;
  friend bool operator==(const RunEntry& a, const RunEntry& b) {
    return a.spec.index == b.spec.index && a.spec.condition == b.spec.condition &&
           a.spec.seed == b.spec.seed && a.file == b.file && a.status == b.status &&
           a.generations_done == b.generations_done;
  }
};

struct ExperimentRecord {
  std::string name;      // experiment.name
  std::string job_json;  // the resolved job (job_to_json)
  int generations = 0;   // evolution.generations of the job
  h5::Provenance provenance;
  std::vector<RunEntry> runs;
};

// Replaces `path` by the record, crash-safely and fsync'ed.
void write_experiment_file(const std::filesystem::path& path, const ExperimentRecord& record);
// StoreError naming the file when it is missing, damaged or not an experiment file.
ExperimentRecord read_experiment_file(const std::filesystem::path& path);

}  // namespace benthic
