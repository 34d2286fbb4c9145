// ExperimentStore::resume: repair, the newest valid checkpoints, truncation, derived files.
#include "jobs/store/experiment_store.hpp"
#include "jobs/store/job_differences.hpp"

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
namespace {

// The only key resume may change, and only upwards: extending a run changes nothing that was
// already computed. (Fewer generations would leave a run's last files unlike those of a job that
// asked for fewer from the start: its last checkpoint bred, its last trajectory missing.)
constexpr const char* kGenerationsKey = "evolution.generations";

std::vector<std::string> differences_but_generations(const JobParams& before,
                                                     const JobParams& after) {
  std::vector<std::string> all = job_differences(before, after);
  std::erase_if(all, [](const std::string& d) {
    return d.rfind(kGenerationsKey + std::string(":"), 0) == 0;
  });
  return all;
}

std::string joined(const std::vector<std::string>& lines, const std::string& indent) {
  std::string text;
  for (const std::string& line : lines) text += "\n" + indent + line;
  return text;
}

// The keyed-by-generation file names gen-NNNNN of trajectories.
std::vector<std::pair<int, std::filesystem::path>> trajectory_files(
    const std::filesystem::path& directory) {
  std::vector<std::pair<int, std::filesystem::path>> found;
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) return found;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    int generation = 0;
    char extension[8] = {};
    const std::string name = entry.path().filename().string();
    if (std::sscanf(name.c_str(), "gen-%d.%7s", &generation, extension) == 2)
      found.emplace_back(generation, entry.path());
  }
  return found;
}

// The best genome of `generation` recorded into `path` (and its XDMF) again, in this process, from
// the population the run file stores, as ChampionTrajectories recorded it.
void record_trajectory_again(const std::filesystem::path& path, const std::filesystem::path& run,
                             const RunSpec& spec, int generation, const JobParams& job,
                             const std::string& job_json, const std::string& program_version) {
  std::optional<TrajectoryTask> task =
      champion_trajectory(RunFile::open(run, h5::Access::read_only).generation(generation), spec,
                          generation, path, job, job_json, program_version);
  if (task) LocalTrajectoryRecorder(job, nullptr).record(std::move(*task));
}

// Removes the trajectories a resumed run will write again, and those its job no longer asks
// for (the old last generation of an extended run); the others get the job as it now is. The
// directory then ends as an uninterrupted job leaves it. A trajectory is derived data: one that
// is damaged, or due and missing (a worker was writing it when the job was killed), is recorded
// again from the run file (and said so in `notes`).
void update_trajectories(const ExperimentLayout& layout, int from_generation, const JobParams& job,
                         const std::string& job_json, const std::filesystem::path& run,
                         const RunSpec& spec, const std::string& program_version,
                         std::vector<std::string>& notes) {
  for (const auto& [generation, path] : trajectory_files(layout.trajectory_directory(spec))) {
    if (generation >= from_generation || !trajectory_due(generation, job)) {
      std::filesystem::remove(path);
    } else if (path.extension() == ".h5") {
      try {
        replace_trajectory_job(path, job_json);
      } catch (const StoreError& e) {
        record_trajectory_again(path, run, spec, generation, job, job_json, program_version);
        notes.push_back("run " + spec.name() + ": trajectory " + path.string() + " was damaged (" +
                        e.problem() + "); recorded again from " + run.string());
      }
    }
  }
  for (int generation = 0; generation < from_generation; ++generation) {
    const std::filesystem::path path = layout.trajectory_file(spec, generation);
    if (!trajectory_due(generation, job) || std::filesystem::exists(path)) continue;
    record_trajectory_again(path, run, spec, generation, job, job_json, program_version);
    notes.push_back("run " + spec.name() + ": trajectory " + path.string() +
                    " was due and missing; recorded again from " + run.string());
  }
}

// The files a kill left half-written: the temporary beside a file being replaced atomically
// (io/h5/atomic_file.hpp: experiment.h5, status.json, checkpoints, trajectories). Nothing reads
// them and the resumed job writes their targets again; left, they would only take space and
// confuse a user listing the directory.
void remove_leftover_temporaries(const ExperimentLayout& layout, const std::vector<RunSpec>& specs,
                                 std::vector<std::string>& notes) {
  std::vector<std::filesystem::path> directories{layout.directory, layout.directory / "runs"};
  for (const RunSpec& spec : specs) {
    directories.push_back(layout.checkpoint_directory(spec));
    directories.push_back(layout.trajectory_directory(spec));
  }
  for (const std::filesystem::path& directory : directories) {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
      const std::filesystem::path& path = entry.path();
      if (!entry.is_regular_file() || !h5::is_temporary_path(path)) continue;
      std::filesystem::remove(path);
      notes.push_back("removed " + path.string() + ", a file a kill left half-written");
    }
  }
}

// Checkpoints newer than the one a run resumes from (damaged ones, or ones a kill left ahead of
// the run file) would only confuse a later resume; the run writes them again.
void remove_checkpoints_after(const std::filesystem::path& directory, int generation) {
  for (const CheckpointFile& file : list_checkpoints(directory))
    if (file.generation > generation) std::filesystem::remove(file.path);
}

// The scored last generation of a finished run, bred into the generation that follows, exactly
// as Run::advance would have bred it had the job asked for more generations.
RunState extend_finished(const RunSpec& spec, const JobParams& job, RunState state) {
  const Condition condition = parse_condition(spec.condition, job.evo.novelty);
  NextPopulation next = breed(state.population, condition, job.evo.evolution, spec.seed,
                              state.generation, state.next_id);
  state.population = std::move(next.individuals);
  state.next_id = next.next_id;
  return state;
}

// Where a run resumes: its newest usable checkpoint (none: it starts over from generation 0).
struct ResumePoint {
  RunSpec spec;
  std::optional<Checkpoint> checkpoint;
  int checkpoint_generations = 0;  // evolution.generations of the job it was made with
  bool rebuild_run_file = false;   // neither copy of the run file was usable
};

ResumePoint find_resume_point(const ExperimentLayout& layout, const RunSpec& spec,
                              const JobParams& job, std::vector<std::string>& notes) {
  ResumePoint point{spec, std::nullopt, 0, false};
  const MirroredRunFile run_file(layout.run_file(spec));
  // Another run's file copied over this one is refused before anything is changed, recover()
  // included (starting the run over would destroy what may be the only copy of another run).
  std::string mismatch;
  try {
    mismatch = run_identity_mismatch(
        RunFile::open(run_file.readable_copy(), h5::Access::read_only).header(), spec,
        job.experiment.name, job_to_json(job));
  } catch (const StoreError&) {
    // Damaged: recover() below repairs it from its mirror, or the run starts over.
  }
  if (!mismatch.empty())
    throw StoreError(run_file.path(), "",
                     mismatch +
                         "; put the run's own file back, or delete it (and its mirror) "
                         "and `benthic resume` does the run again");
  int done = 0;
  try {
    const std::string repaired = run_file.recover();
    if (!repaired.empty()) notes.push_back("run " + spec.name() + ": " + repaired);
    done = run_file.generations_done();
  } catch (const StoreError& e) {
    // Its rows cannot be trusted; the run is a pure function of the job, so starting it over
    // reproduces them (at the cost of the time already spent).
    notes.push_back("run " + spec.name() + " starts over from generation 0: " + e.what());
    point.rebuild_run_file = true;
    return point;
  }
  // A checkpoint is usable only when the run file holds every generation before it.
  CheckpointSearch search = find_newest_checkpoint(layout.checkpoint_directory(spec), done);
  for (const std::string& w : search.warnings) notes.push_back("run " + spec.name() + ": " + w);
  if (!search.checkpoint) {
    if (done > 0 || !search.warnings.empty())
      notes.push_back("run " + spec.name() +
                      " has no usable checkpoint and starts over from generation 0");
    return point;
  }
  const Checkpoint& c = *search.checkpoint;
  if (c.spec.name() != spec.name() || c.spec.index != spec.index)
    throw StoreError(search.path, "",
                     "is a checkpoint of run " + c.spec.name() + ", not of " + spec.name());
  const JobParams made_with = job_from_json(c.job_json, search.path.string() + " (its job)");
  const std::vector<std::string> differ = differences_but_generations(made_with, job);
  if (!differ.empty())
    throw std::runtime_error("cannot resume run " + spec.name() + ": checkpoint " +
                             search.path.string() +
                             " was made with other parameters than the experiment's job (the "
                             "checkpoint's value -> the job's):" +
                             joined(differ, "  "));
  if (c.state.generation > job.evo.evolution.generations)
    throw std::runtime_error("cannot resume run " + spec.name() + " with " + kGenerationsKey +
                             " = " + std::to_string(job.evo.evolution.generations) +
                             ": it has already done " + std::to_string(c.state.generation) +
                             " generations");
  point.checkpoint = std::move(search.checkpoint);
  point.checkpoint_generations = made_with.evo.evolution.generations;
  return point;
}

// Brings a run's files back to its resume point — the run file truncated to the checkpoint's
// generation, later checkpoints and trajectories removed — and makes the run.
Run continue_from(const ExperimentLayout& layout, ResumePoint point, const JobParams& job,
                  const std::string& job_json, const h5::Provenance& provenance,
                  std::vector<std::string>& notes) {
  const RunSpec& spec = point.spec;
  const MirroredRunFile run_file(layout.run_file(spec));
  const std::filesystem::path checkpoints = layout.checkpoint_directory(spec);
  if (point.rebuild_run_file) run_file.create(run_file_header(spec, job, job_json, provenance));
  std::optional<Run> run;
  if (point.checkpoint) {
    RunState state = std::move(point.checkpoint->state);
    // A finished run's checkpoint holds its scored last generation: breed it on.
    if (state.generation >= point.checkpoint_generations &&
        state.generation < job.evo.evolution.generations) {
      state = extend_finished(spec, job, std::move(state));
      // The checkpoint of this generation now holds its bred population, as in a job that had
      // asked for more generations from the start.
      save_checkpoint(checkpoints,
                      {spec, state, job_json,
                       stored_descriptor_dimension(spec.condition, job.world.descriptors),
                       provenance.program_version},
                      job.output.checkpoints_kept);
    }
    run.emplace(spec, job.evo, job.world, std::move(state));
  } else {
    run.emplace(spec, job.evo, job.world);
  }
  run_file.truncate(run->generation());
  remove_checkpoints_after(checkpoints, point.checkpoint ? run->generation() : -1);
  // A kill between a checkpoint's rename and the pruning of the oldest left one too many.
  keep_newest_checkpoints(checkpoints, job.output.checkpoints_kept);
  update_trajectories(layout, run->generation(), job, job_json, run_file.path(), spec,
                      provenance.program_version, notes);
  run_file.replace_job(job_json);
  if (run->finished()) run_file.finish();
  return std::move(*run);
}

// experiment.h5 made again from the run files, which hold everything it lists (each run's
// identity, generations done, the job and who made it); StoreError naming what is missing when
// they do not make a whole experiment.
ExperimentRecord record_from_run_files(const ExperimentLayout& layout, const std::string& damage) {
  const std::filesystem::path runs = layout.directory / "runs";
  std::vector<RunFileHeader> headers;
  std::vector<int> done;
  std::error_code error;
  if (std::filesystem::is_directory(runs, error))
    for (const auto& entry : std::filesystem::directory_iterator(runs))
      if (entry.path().extension() == ".h5") {
        const MirroredRunFile copies(entry.path());
        const RunFile file = RunFile::open(copies.readable_copy(), h5::Access::read_only);
        headers.push_back(file.header());
        done.push_back(file.generations_done());
      }
  if (headers.empty())
    throw StoreError(layout.experiment_file(), "",
                     damage +
                         ", and runs/ holds no run file to "
                         "make it again from");
  // The job with the most generations: a kill while resume raised them leaves both.
  std::size_t newest = 0;
  for (std::size_t i = 0; i < headers.size(); ++i)
    if (job_from_json(headers[i].job_json).evo.evolution.generations >
        job_from_json(headers[newest].job_json).evo.evolution.generations)
      newest = i;
  const JobParams job = job_from_json(headers[newest].job_json);
  ExperimentRecord record;
  record.name = headers[newest].experiment;
  record.job_json = headers[newest].job_json;
  record.generations = job.evo.evolution.generations;
  record.provenance = headers[newest].provenance;
  for (const RunSpec& spec : expand_runs(job.experiment)) {
    const auto found = std::find_if(headers.begin(), headers.end(), [&](const RunFileHeader& h) {
      return h.spec.name() == spec.name();
    });
    if (found == headers.end())
      throw StoreError(layout.experiment_file(), "",
                       damage + ", and the run file of " + spec.name() +
                           " is missing: it cannot be made again from the run files");
    const std::string mismatch = run_identity_mismatch(*found, spec, record.name, record.job_json);
    if (!mismatch.empty()) throw StoreError(layout.run_file(spec), "", mismatch);
    const int generations = done[static_cast<std::size_t>(found - headers.begin())];
    record.runs.push_back(
        {spec, ExperimentLayout::run_file_name(spec),
         generations >= record.generations ? RunStatus::finished : RunStatus::stopped,
         generations});
  }
  return record;
}

}  // namespace

ResumedExperiment ExperimentStore::resume(const std::filesystem::path& directory,
                                          const std::vector<std::string>& overrides,
                                          const h5::Provenance& provenance) {
  ExperimentLayout layout{directory};
  if (!std::filesystem::exists(layout.experiment_file()))
    throw std::runtime_error(directory.string() +
                             " holds no experiment (no experiment.h5); start one with `benthic "
                             "run JOB.toml --out " +
                             directory.string() + "`");
  DirectoryLock lock(layout.lock_file());
  std::vector<std::string> notes;
  ExperimentRecord record;
  try {
    record = read_experiment_file(layout.experiment_file());
  } catch (const StoreError& e) {
    // Derived from the run files, and rewritten whole after every generation: made again.
    record = record_from_run_files(layout, e.what());
    notes.push_back(layout.experiment_file().string() + " was damaged (" + e.problem() +
                    "); made again from the run files");
  }
  const std::string stored_source = layout.experiment_file().string() + " (its job)";
  const JobParams stored = job_from_json(record.job_json, stored_source);
  require_current_model_revision(stored, layout.experiment_file().string(),
                                 record.provenance.program_version, "resuming it");
  const JobParams job =
      overrides.empty() ? stored : parse_job(job_to_toml(stored), stored_source, overrides).params;

  const std::vector<std::string> changed = differences_but_generations(stored, job);
  if (!changed.empty())
    throw std::runtime_error("cannot resume " + directory.string() +
                             " with other parameters than it was started with; resume may "
                             "change only " +
                             kGenerationsKey + ". Changed:" + joined(changed, "  "));
  const int generations = job.evo.evolution.generations;
  if (generations < stored.evo.evolution.generations)
    throw std::runtime_error("cannot resume " + directory.string() + " with fewer generations (" +
                             std::to_string(generations) + ") than it was started with (" +
                             std::to_string(stored.evo.evolution.generations) +
                             "): " + kGenerationsKey + " may only grow");
  if (generations != stored.evo.evolution.generations)
    notes.push_back(std::string(kGenerationsKey) + " changes from " +
                    std::to_string(stored.evo.evolution.generations) + " to " +
                    std::to_string(generations) + ": every run continues to generation " +
                    std::to_string(generations - 1));

  const std::vector<RunSpec> specs = expand_runs(job.experiment);
  if (specs.size() != record.runs.size())
    throw StoreError(layout.experiment_file(), "/runs",
                     "damaged: lists " + std::to_string(record.runs.size()) +
                         " runs where its job has " + std::to_string(specs.size()));
  record.job_json = job_to_json(job);
  record.generations = generations;

  // Every run is checked before any file is changed: a refusal leaves the directory as it was
  // (but for run files repaired from their mirrors, which is always right).
  std::vector<ResumePoint> points;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const RunEntry& entry = record.runs[i];
    if (entry.spec.name() != specs[i].name() || entry.spec.index != specs[i].index)
      throw StoreError(layout.experiment_file(), "/runs",
                       "damaged: run " + std::to_string(i) + " is " + entry.spec.name() +
                           " where its job has " + specs[i].name());
    points.push_back(find_resume_point(layout, specs[i], job, notes));
  }
  remove_leftover_temporaries(layout, specs, notes);
  std::vector<Run> runs;
  for (ResumePoint& point : points) {
    Run run = continue_from(layout, std::move(point), job, record.job_json, provenance, notes);
    RunEntry& entry = record.runs.at(run.spec().index);
    entry.generations_done = run.generation();
    entry.status = run.finished() ? RunStatus::finished : RunStatus::running;
    runs.push_back(std::move(run));
  }
  write_experiment_file(layout.experiment_file(), record);
  const bool all_finished =
      std::all_of(runs.begin(), runs.end(), [](const Run& r) { return r.finished(); });
  ExperimentStore store(std::move(layout), std::move(lock), job, std::move(record),
                        provenance.program_version);
  write_stored_status(store.layout_, store.record_, runs, all_finished ? "finished" : "running");
  return {std::move(store), job, std::move(runs), std::move(notes), all_finished};
}

}  // namespace benthic
