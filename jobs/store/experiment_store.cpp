#include "jobs/store/experiment_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/world/descriptors.hpp"
#include "engine/world/simulate.hpp"
#include "evo/breeding.hpp"
#include "io/genome/genome_file.hpp"
#include "io/h5/atomic_file.hpp"
#include "io/job/job_file.hpp"
#include "io/store/checkpoint.hpp"
#include "io/store/model_revision_check.hpp"
#include "io/store/run_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "jobs/cli/console_progress.hpp"
#include "jobs/cli/stop_signal.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/monitor/experiment_monitor.hpp"
#include "jobs/monitor/status_file.hpp"
#include "jobs/store/champion_trajectories.hpp"

namespace benthic {

RunFileHeader run_file_header(const RunSpec& spec, const JobParams& job,
                              const std::string& job_json, const h5::Provenance& provenance) {
  return {spec, job.experiment.name, job_json,
          stored_descriptor_dimension(spec.condition, job.world.descriptors), provenance};
}

ExperimentStore::ExperimentStore(ExperimentLayout layout, DirectoryLock lock, JobParams job,
                                 ExperimentRecord record, std::string program_version)
    : layout_(std::move(layout)),
      lock_(std::move(lock)),
      job_(std::move(job)),
      record_(std::move(record)),
      program_version_(std::move(program_version)),
      last_generation_(record_.runs.size(), std::chrono::steady_clock::now()) {}

ExperimentStore ExperimentStore::create(const std::filesystem::path& directory,
                                        const JobParams& job, const h5::Provenance& provenance,
                                        bool force) {
  ExperimentLayout layout{directory};
  // The lock first: a directory another process is writing is in use, whatever it holds.
  std::filesystem::create_directories(directory);
  DirectoryLock lock(layout.lock_file());
  if (std::filesystem::exists(layout.experiment_file()) && !force)
    throw std::runtime_error(directory.string() +
                             " already holds an experiment (experiment.h5): continue it with "
                             "`benthic resume " +
                             directory.string() +
                             "`, or start it over with --force (deleting its results)");
  for (const char* name :
       {"experiment.h5", "status.json", "events.jsonl", "runs", "checkpoints", "trajectories"})
    std::filesystem::remove_all(directory / name);

  ExperimentRecord record;
  record.name = job.experiment.name;
  record.job_json = job_to_json(job);
  record.generations = job.evo.evolution.generations;
  record.provenance = provenance;
  std::filesystem::create_directories(directory / "runs");
  for (const RunSpec& spec : expand_runs(job.experiment)) {
    MirroredRunFile(layout.run_file(spec))
        .create(run_file_header(spec, job, record.job_json, provenance));
    record.runs.push_back({spec, ExperimentLayout::run_file_name(spec), RunStatus::running, 0});
  }
  // experiment.h5 last: its presence says that the directory holds a whole experiment.
  write_experiment_file(layout.experiment_file(), record);
  ExperimentStore store(std::move(layout), std::move(lock), job, std::move(record),
                        provenance.program_version);
  store.write_status("running");
  return store;
}

void ExperimentStore::generation_scored(const Run& run, const GenerationStats& stats) {
  const std::size_t index = run.spec().index;
  const auto now = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(now - last_generation_.at(index)).count();
  last_generation_[index] = now;
  MirroredRunFile(layout_.run_file(run.spec()))
      .append_generation(run.state().population, stats, wall, run.state().archive);
}

void ExperimentStore::run_advanced(const Run& run) {
  const RunSpec& spec = run.spec();
  save_checkpoint(
      layout_.checkpoint_directory(spec),
      {spec, run.state(), record_.job_json,
       stored_descriptor_dimension(spec.condition, job_.world.descriptors), program_version_},
      job_.output.checkpoints_kept);
  if (run.finished()) MirroredRunFile(layout_.run_file(spec)).finish();
  RunEntry& entry = record_.runs.at(spec.index);
  entry.generations_done = run.generation();
  entry.status = run.finished() ? RunStatus::finished : RunStatus::running;
  write_experiment_file(layout_.experiment_file(), record_);
}

void ExperimentStore::close() {
  for (RunEntry& entry : record_.runs)
    if (entry.status != RunStatus::finished) entry.status = RunStatus::stopped;
  write_experiment_file(layout_.experiment_file(), record_);
}

// The progress the table of runs holds; the monitor adds the rates while the job runs.
void ExperimentStore::write_status(const std::string& state) const {
  write_status_file(layout_.status_file(), progress_of_record(record_, state));
}

std::string ExperimentStore::summary() const {
  const std::string dir = layout_.directory.string();
  std::ostringstream out;
  out << "results in " << dir << "/:\n"
      << "  experiment.h5           the job, who ran it, and the table of runs\n"
      << "  runs/<run>.h5           per generation: populations, genomes, statistics, archive\n"
      << "  checkpoints/<run>/      the newest " << job_.output.checkpoints_kept
      << " checkpoint(s) of each run (benthic resume " << dir << ")\n";
  if (job_.output.trajectory_every > 0)
    out << "  trajectories/<run>/     replays of best genomes: open the .xmf files in ParaView\n";
  out << "  status.json             progress (benthic watch " << dir << ")\n"
      << "  events.jsonl            a JSON line per generation, start, stop (tail -f)\n"
      << "inspect with `benthic info " << dir << "` (or `benthic info " << dir
      << "/runs/<run>.h5`); read with h5py as docs/hdf5-schema.md describes";
  return out.str();
}

}  // namespace benthic
