// `benthic plan JOB.toml [--workers N] [--from DIR] [--set k=v]... [--json]`: what a job will
// cost before it is submitted (jobs/plan/cost_model.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include <CLI/CLI.hpp>

#include "evo/condition.hpp"
#include "io/job/job_file.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/plan/cost_model.hpp"
#include "jobs/plan/farm_model.hpp"

namespace benthic {
namespace {

struct PlanArguments {
  JobArguments job;
  int workers = 16;
  int tasks_per_node = 16;
  std::string from;
  bool json = false;
  bool farm = false;
};

std::string human_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024 && u < 4) bytes /= 1024, ++u;
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %s", bytes, units[u]);
  return text;
}

std::string hours_minutes(double seconds) {
  const long total = std::lround(std::ceil(seconds / 60.0));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

}  // namespace

void add_plan_command(CLI::App& app, const Console& console) {
  CLI::App* command = app.add_subcommand(
      "plan", "predict a job's cost: evaluations, CPU-hours, wall time, memory, disk");
  command->footer(
      "Counts the simulations the job needs (every genome of generation 0, then per generation "
      "the children that are crossed or mutated: a plain copy reuses its parent's result; "
      "world.noise_draws times each), multiplies them by a model of the time one evaluation "
      "takes, and spreads them over N workers (runs advance independently, so workers share "
      "every run's evaluations; each generation still waits for its slowest evaluation, about "
      "three times the mean). The time model is measured in the run files of an earlier (pilot) "
      "experiment with --from DIR: the mean time of each generation's simulated genomes, later "
      "generations costing what its last five did; without --from a rough default "
      "(docs/mpi-farm.md, \"Sizing a job\"). Also: the master's novelty scoring, memory per rank "
      "and the disk for run files, checkpoints and (at most) trajectories, and an sbatch line "
      "(memory per CPU such that rank 0's node of --tasks-per-node tasks holds the master). "
      "Predictions from a pilot are lower bounds when organisms keep growing.\n"
      "Examples:\n"
      "  benthic plan jobs/paper.toml --workers 64\n"
      "  benthic plan jobs/paper.toml --workers 64 --from results/pilot --json");
  auto args = std::make_shared<PlanArguments>();
  add_job_arguments(*command, args->job);
  command->add_option("--workers", args->workers, "worker ranks (mpirun -np N+1)")
      ->check(CLI::Range(1, 1000000));
  command
      ->add_option("--tasks-per-node", args->tasks_per_node,
                   "MPI tasks on each node of the cluster (its cores): sizes the sbatch line's "
                   "--mem-per-cpu so that rank 0's node holds the master (default 16)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--from", args->from,
                      "an experiment directory whose measured evaluation times to use");
  command->add_flag("--json", args->json, "print the plan as one JSON object");
  command->add_flag("--farm", args->farm,
                    "also simulate the master/worker farm event by event at 16, 64, 256, 1024 "
                    "and 4096 workers (and --workers): wall time, efficiency, master load");
  command->callback([args, console] {
    const JobParams job = load_job(args->job.path, args->job.overrides).params;
    const EvaluationTimeModel times =
        args->from.empty() ? default_time_model(job) : measured_time_model(args->from);
    const CostPlan p = plan_job(job, args->workers, times);
    const double hours = p.wall_seconds / 3600.0;
    // sbatch --time and memory with a margin of half again. SLURM pools --mem-per-cpu over the
    // tasks of a node, so rank 0's node of k tasks needs the master and k - 1 workers: the master's
    // excess is shared by k, and --ntasks-per-node makes k what was assumed.
    const int tasks = args->workers + 1;
    const int per_node = std::min(tasks, args->tasks_per_node);
    const double excess = std::max(0.0, p.master_memory_bytes - p.worker_memory_bytes);
    const double mem = 1.5 * (p.worker_memory_bytes + excess / per_node);
    std::string sbatch =
        "sbatch --ntasks=" + std::to_string(tasks) +
        " --time=" + hours_minutes(1.5 * p.wall_seconds) + ":00" +
        " --mem-per-cpu=" + std::to_string(static_cast<long long>(std::ceil(mem / 1048576.0))) +
        "M";
    if (tasks > per_node) sbatch += " --ntasks-per-node=" + std::to_string(per_node);
    // Each novelty condition's archive growth, which sizes the master's memory and scoring.
    nlohmann::ordered_json growth = nlohmann::ordered_json::object();
    std::string growth_text;
    for (const std::string& condition : job.experiment.conditions) {
      if (!parse_condition(condition, job.evo.novelty).uses_novelty()) continue;
      const double entries = archive_growth(job, times, condition);
      growth[condition] = entries;
      char part[96];
      std::snprintf(part, sizeof part, "%s%s %.1f", growth_text.empty() ? "" : ", ",
                    condition.c_str(), entries);
      growth_text += part;
    }
    if (!growth_text.empty())
      growth_text += times.archive_growth.empty()
                         ? " entries per generation at most (the population; --from measures it)"
                         : " entries per generation, measured";
    std::vector<FarmPrediction> farm;
    if (args->farm)
      for (int n : {16, 64, 256, 1024, 4096, args->workers})
        farm.push_back(simulate_farm(job, times, n, MasterCosts{}));
    if (args->json) {
      nlohmann::ordered_json j{{"job", args->job.path},
                               {"workers", args->workers},
                               {"time_model", times.source},
                               {"runs", p.runs},
                               {"evaluations", p.evaluations},
                               {"cpu_hours", p.cpu_seconds / 3600.0},
                               {"master_hours", p.master_seconds / 3600.0},
                               {"wall_hours", hours},
                               {"efficiency", p.efficiency},
                               {"worker_memory_bytes", p.worker_memory_bytes},
                               {"master_memory_bytes", p.master_memory_bytes},
                               {"archive_growth", growth},
                               {"result_bytes", p.result_bytes},
                               {"checkpoint_bytes", p.checkpoint_bytes},
                               {"trajectory_bytes_at_most", p.trajectory_bytes},
                               {"sbatch", sbatch}};
      for (const FarmPrediction& f : farm)
        j["farm"].push_back({{"workers", f.workers},
                             {"wall_hours", f.wall_seconds / 3600.0},
                             {"efficiency", f.efficiency},
                             {"master_utilisation", f.master_utilisation}});
      console.out << j.dump(2) << "\n";
      return;
    }
    char line[256];
    console.out << "job          " << args->job.path << ": " << p.runs << " runs, population "
                << job.evo.evolution.population << ", generations " << job.evo.evolution.generations
                << "\n"
                << "time model   " << times.source << "\n";
    std::snprintf(line, sizeof line,
                  "evaluations  %.0f\nCPU time     %.1f CPU-hours of workers, %.2f hours of the "
                  "master's novelty scoring\nwall time    %.2f hours on %d workers (efficiency "
                  "%.0f %%)\n",
                  p.evaluations, p.cpu_seconds / 3600.0, p.master_seconds / 3600.0, hours,
                  args->workers, 100.0 * p.efficiency);
    console.out << line << "memory       " << human_bytes(p.worker_memory_bytes) << " per worker, "
                << human_bytes(p.master_memory_bytes) << " for the master\n";
    if (!growth_text.empty()) console.out << "archive      " << growth_text << "\n";
    console.out << "disk         " << human_bytes(p.result_bytes) << " of run files, "
                << human_bytes(p.checkpoint_bytes) << " of checkpoints, at most "
                << human_bytes(p.trajectory_bytes) << " of trajectories\n"
                << "submit       " << sbatch << " cluster/experiment.sbatch ...\n";
    if (!farm.empty()) {
      console.out << "farm model   (docs/mpi-farm.md, \"Scaling past this machine\")\n"
                  << "   workers   wall hours   efficiency   master busy\n";
      for (const FarmPrediction& f : farm) {
        std::snprintf(line, sizeof line, "%10d %12.3f %11.0f %% %11.0f %%\n", f.workers,
                      f.wall_seconds / 3600.0, 100.0 * f.efficiency, 100.0 * f.master_utilisation);
        console.out << line;
      }
    }
  });
}

}  // namespace benthic
