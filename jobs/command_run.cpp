// `benthic run JOB.toml`: evolves every run of the job (conditions x seeds).
#include <CLI/CLI.hpp>
#include <memory>

#include "io/job_file.hpp"
#include "jobs/commands.hpp"
#include "jobs/console_progress.hpp"
#include "jobs/evaluator_factory.hpp"
#include "jobs/experiment.hpp"
#include "jobs/stop_signal.hpp"

namespace benthic {

void add_run_command(CLI::App& app, const Console& console) {
  auto args = std::make_shared<JobArguments>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Evolve every run of a job: each condition with each of its seeds. Without mpirun (or with "
      "one rank) every evaluation runs in this process; under `mpirun -np N` rank 0 runs the "
      "genetic algorithm of every run and ranks 1..N-1 evaluate genomes. One progress line is "
      "printed per generation of each run.");
  add_job_arguments(*command, *args);
  command->callback([args, console] {
    const ResolvedJob job = load_job(args->path, args->overrides);
    const JobParams& p = job.params;
    install_stop_signals();
    std::vector<Run> runs;
    for (const RunSpec& spec : expand_runs(p.experiment))
      runs.emplace_back(spec, p.evo, p.world.input_count());
    auto evaluator = make_evaluator(p, stop_requested, console.err);
    ConsoleProgress progress(console.out, runs.size(), p.evo.evolution.generations);
    console.out << "benthic run: " << runs.size() << " runs of " << p.evo.evolution.population
                << " genomes for " << p.evo.evolution.generations << " generations ("
                << enum_name(p.preset) << " preset), " << process_count() << " process(es)"
                << std::endl;
    ExperimentDriver driver(std::move(runs), *evaluator, progress);
    if (!driver.run(stop_requested))
      throw std::runtime_error("stopped by signal " + std::to_string(stop_signal()) +
                               " before the job finished");
    console.out << "benthic run: all " << driver.runs().size() << " runs finished" << std::endl;
  });
}

}  // namespace benthic
