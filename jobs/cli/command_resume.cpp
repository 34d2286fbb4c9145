// `benthic resume DIR [--set evolution.generations=N]`: continues an experiment from its newest
// valid checkpoints, writing exactly what an uninterrupted job would have written.
#include <CLI/CLI.hpp>
#include <memory>

#include "jobs/cli/commands.hpp"
#include "jobs/cli/stop_signal.hpp"
#include "jobs/farm/evaluator_factory.hpp"
#include "jobs/store/evolve_and_store.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {
namespace {

struct ResumeArguments {
  std::string directory;
  std::vector<std::string> overrides;
  ConsoleOptions console;
};

}  // namespace

void add_resume_command(CLI::App& app, const Console& console) {
  auto args = std::make_shared<ResumeArguments>();
  CLI::App* command = app.add_subcommand(
      "resume",
      "continue a stopped or killed experiment (or extend a finished one) from its checkpoints");
  command->footer(
      "Continue an experiment that was stopped or killed (or extend a finished one) from the "
      "newest valid checkpoint of each run. The job is the one stored in DIR/experiment.h5; the "
      "rows a run file holds beyond its checkpoint are removed and computed again, so the results "
      "are those of an uninterrupted job.\n\n"
      "A damaged checkpoint is reported and the one before it is used; a run file damaged by a "
      "kill is restored from its mirror. Only evolution.generations may be changed, and only "
      "increased (--set evolution.generations=N extends every run); any other difference from "
      "the stored job or from a checkpoint's is refused, listing the keys. A finished "
      "experiment with nothing more to do exits with 0. Progress is printed as by `benthic run` "
      "(--quiet, --progress), and DIR/events.jsonl gets a resume line.");
  command->add_option("DIR", args->directory, "the experiment's directory (benthic run --out)")
      ->required();
  command
      ->add_option(
          "--set", args->overrides,
          "change the stored job; only evolution.generations=N (more than before) is accepted")
      ->type_name("evolution.generations=N")
      ->allow_extra_args(false);
  add_console_arguments(*command, args->console);
  command->callback([args, console] {
    ResumedExperiment resumed = ExperimentStore::resume(
        args->directory, args->overrides,
        h5::current_provenance(BENTHIC_VERSION, process_count(console.farm)));
    for (const std::string& note : resumed.notes) console.out << "benthic resume: " << note << '\n';
    const int generations = resumed.job.evo.evolution.generations;
    if (resumed.all_finished) {
      console.out << "benthic resume: " << args->directory
                  << " is finished: every run has done its " << generations
                  << " generations. Nothing to do; to go further, ask for more with --set "
                     "evolution.generations=N"
                  << std::endl;
      return;
    }
    std::size_t waiting = 0;
    for (const Run& run : resumed.runs) {
      if (run.finished()) continue;
      ++waiting;
      console.out << "benthic resume: run " << run.spec().name() << " continues at generation "
                  << run.generation() << " of " << generations << '\n';
    }
    console.out << "benthic resume: " << waiting << " of " << resumed.runs.size()
                << " runs to continue, " << process_count(console.farm) << " process(es)"
                << std::endl;
    const std::size_t count = resumed.runs.size();
    if (!evolve_and_store(std::move(resumed.runs), resumed.job, resumed.store, console.farm,
                          SessionStart::resumed, args->console, console.out))
      throw std::runtime_error("stopped by signal " + std::to_string(stop_signal()) +
                               " before the job finished; every run is checkpointed: continue "
                               "with `benthic resume " +
                               args->directory + "`");
    console.out << "benthic resume: all " << count << " runs finished\n"
                << resumed.store.summary() << std::endl;
  });
}

}  // namespace benthic
