// `benthic run JOB.toml [--out DIR] [--force]`: evolves every run of the job (conditions x
// seeds), storing everything in DIR (jobs/store/experiment_store.hpp).
#include <CLI/CLI.hpp>
#include <memory>

#include "io/job/job_file.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/cli/stop_signal.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/store/evolve_and_store.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {
namespace {

struct RunArguments {
  JobArguments job;
  std::string out;
  bool force = false;
  ConsoleOptions console;
};

}  // namespace

void add_run_command(CLI::App& app, const Console& console) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand(
      "run", "evolve every run of a job (under mpirun: rank 0 the GA, the others evaluate)");
  command->footer(
      "Evolve every run of a job: each condition with each of its seeds. Without mpirun (or with "
      "one rank) every evaluation runs in this process; under `mpirun -np N` rank 0 runs the "
      "genetic algorithm of every run and ranks 1..N-1 evaluate genomes. One progress line is "
      "printed per generation of each run (each line stamped with the UTC time), and an overall "
      "line (runs done, evaluations per second, elapsed, time left, learnt from the evaluation "
      "times seen) that DIR/status.json also holds; --quiet prints only the overall lines, "
      "--progress=bar a bar instead. DIR/events.jsonl gets a JSON line per generation of each "
      "run and per start, stop and failure, for `tail -f` or a script; `benthic watch DIR` "
      "follows the runs (docs/mpi-farm.md).\n\n"
      "Writes DIR/experiment.h5 (the job and the table of runs), DIR/runs/<run>.h5 (every "
      "generation), DIR/checkpoints/<run>/ (to continue with `benthic resume DIR`), "
      "DIR/trajectories/<run>/ (replays for ParaView) and DIR/status.json. Inspect them with "
      "`benthic info DIR`; docs/hdf5-schema.md describes every dataset. SIGTERM, SIGUSR1 or "
      "Ctrl-C stop the job within a step of the evaluation running in this process (it is done "
      "again on resume), or at the next result of the MPI farm; a second one exits at once. The "
      "runs are checkpointed after every generation.");
  add_job_arguments(*command, args->job);
  command
      ->add_option("--out", args->out, "the output directory (default: results/<experiment.name>)")
      ->type_name("DIR");
  command->add_flag("--force", args->force,
                    "start over in an output directory that already holds an experiment, "
                    "deleting its results");
  add_console_arguments(*command, args->console);
  command->callback([args, console] {
    const ResolvedJob job = load_job(args->job.path, args->job.overrides);
    const JobParams& p = job.params;
    const std::filesystem::path out =
        args->out.empty() ? default_output_directory(p) : std::filesystem::path(args->out);
    ExperimentStore store = ExperimentStore::create(
        out, p, h5::current_provenance(BENTHIC_VERSION, process_count(console.farm)), args->force);
    std::vector<Run> runs;
    for (const RunSpec& spec : expand_runs(p.experiment)) runs.emplace_back(spec, p.evo, p.world);
    console.out << "benthic run: " << runs.size() << " runs of " << p.evo.evolution.population
                << " genomes for " << p.evo.evolution.generations << " generations ("
                << enum_name(p.preset) << " preset), " << process_count(console.farm)
                << " process(es), results in " << out.string() << std::endl;
    const std::size_t count = runs.size();
    if (!evolve_and_store(std::move(runs), p, store, console.farm, SessionStart::started,
                          args->console, console.out))
      throw std::runtime_error("stopped by signal " + std::to_string(stop_signal()) +
                               " before the job finished; every run is checkpointed: continue "
                               "with `benthic resume " +
                               out.string() + "`");
    console.out << "benthic run: all " << count << " runs finished\n"
                << store.summary() << std::endl;
  });
}

}  // namespace benthic
