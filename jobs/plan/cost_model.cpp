#include "jobs/plan/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "evo/condition.hpp"
#include "evo/novelty.hpp"
#include "io/store/run_file.hpp"
#include "jobs/plan/farm_model.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {
namespace {

// A number as short as it reads: 82.5, not 82.500000.
std::string shortest_text(double value) {
  std::ostringstream text;
  text << std::setprecision(4) << value;
  return text.str();
}

constexpr int kTail = 5;  // generations whose mean stands for the generations past a pilot
// Bytes of one stored individual row besides its descriptor, and of one live cell in a worker
// (CellStore, CellBiology with its noise generator, contacts, GRN state), measured on 0.2.0.
constexpr double kRowBytes = 250.0;
constexpr double kCellBytes = 8500.0;
constexpr double kProcessBytes = 40e6;
// The master's resident memory with no archive: 29.9 MB measured for a survival-only job.
constexpr double kMasterProcessBytes = 30e6;
constexpr double kFrameCellBytes = 80.0;
// Bytes of one population member in the master besides its descriptor: genome, lineage, results.
constexpr double kMemberBytes = 1000.0;

int elites(const JobParams& job, const Condition& condition) {
  if (job.evo.evolution.elites == EliteRule::best) return 1;
  return static_cast<int>(condition.objectives.size());
}

}  // namespace

double archive_growth(const JobParams& job, const EvaluationTimeModel& times,
                      const std::string& condition) {
  const auto measured = times.archive_growth.find(condition);
  return measured != times.archive_growth.end() ? measured->second : job.evo.evolution.population;
}

double EvaluationTimeModel::at(int generation) const {
  if (mean_seconds.empty()) return 0;
  if (generation < static_cast<int>(mean_seconds.size())) return mean_seconds[generation];
  const std::size_t from = mean_seconds.size() - std::min<std::size_t>(kTail, mean_seconds.size());
  double sum = 0;
  for (std::size_t g = from; g < mean_seconds.size(); ++g) sum += mean_seconds[g];
  return sum / static_cast<double>(mean_seconds.size() - from);
}

EvaluationTimeModel default_time_model(const JobParams& job) {
  EvaluationTimeModel m;
  // A whole-duration organism at max_cells: about 1.1 us per cell-step (docs/benchmarks.md).
  const double steps = job.world.simulation.duration / job.world.simulation.dt;
  m.max_seconds = 1.1e-6 * steps * job.world.simulation.max_cells;
  for (int g = 0; g < job.evo.evolution.generations; ++g)
    m.mean_seconds.push_back(std::min(0.005 + 0.02 * g, m.max_seconds));
  m.bytes_per_row = 0;  // from the descriptor dimension, in plan_job
  m.source =
      "default model: 5 ms per evaluation at generation 0, 20 ms more per generation, at most " +
      shortest_text(m.max_seconds) + " s (a guess; measure a pilot and use --from)";
  return m;
}

EvaluationTimeModel measured_time_model(const std::filesystem::path& directory) {
  std::vector<double> sum, count;
  std::vector<std::vector<double>> samples;
  double bytes = 0, rows = 0, longest = 0, evaluations = 0;
  std::map<std::string, double> archived, archive_generations;  // by condition
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory / "runs")) {
    if (entry.path().extension() != ".h5") continue;
    // A running job's run file is read through the copy that is whole right now.
    const RunFile run =
        RunFile::open(MirroredRunFile(entry.path()).readable_copy(), h5::Access::read_only);
    const int done = run.generations_done();
    if (done > 0) {
      const std::string condition = run.header().spec.condition;
      archived[condition] += static_cast<double>(run.statistics().back().stats.archive_size);
      archive_generations[condition] += done;
    }
    run.for_each_generation([&](int g, const std::vector<Individual>& population) {
      if (static_cast<int>(sum.size()) <= g)
        sum.resize(g + 1, 0.0), count.resize(g + 1, 0.0), samples.resize(g + 1);
      for (const Individual& ind : population) {
        rows += 1;
        if (!ind.needs_evaluation) continue;
        sum[g] += ind.evaluation.seconds, count[g] += 1, evaluations += 1;
        samples[g].push_back(ind.evaluation.seconds);
        longest = std::max(longest, ind.evaluation.seconds);
      }
    });
    bytes += static_cast<double>(std::filesystem::file_size(entry.path()));
    ++files;
  }
  EvaluationTimeModel m;
  for (std::size_t g = 0; g < sum.size() && count[g] > 0; ++g) {
    m.mean_seconds.push_back(sum[g] / count[g]);
    m.samples.push_back(std::move(samples[g]));
  }
  if (m.mean_seconds.empty())
    throw std::runtime_error(directory.string() + " holds no finished generation to measure");
  m.max_seconds = longest;
  m.bytes_per_row = rows > 0 ? bytes / rows : 0;
  for (const auto& [condition, entries] : archived)
    m.archive_growth[condition] = entries / archive_generations[condition];
  m.source = "measured in " + directory.string() + ": " + std::to_string(files) + " run files, " +
             std::to_string(m.mean_seconds.size()) + " generations, " +
             std::to_string(static_cast<long long>(evaluations)) +
             " evaluations; later generations cost what its last " + std::to_string(kTail) +
             " did (organisms usually keep getting slower: read it as a lower bound)";
  return m;
}

double evaluations_in_generation(const JobParams& job, const std::string& condition_name,
                                 int generation) {
  const EvolutionParams& e = job.evo.evolution;
  const double draws = job.world.simulation.noise_draws;
  if (generation == 0) return draws * e.population;
  const Condition condition = parse_condition(condition_name, job.evo.novelty);
  const double changed = 1.0 - (1.0 - e.crossover_rate) * (1.0 - e.mutation_rate);
  return draws * (e.population - elites(job, condition)) * changed;
}

CostPlan plan_job(const JobParams& job, int workers, const EvaluationTimeModel& times) {
  if (workers < 1) throw std::invalid_argument("--workers must be at least 1");
  CostPlan p;
  const std::vector<RunSpec> runs = expand_runs(job.experiment);
  p.runs = runs.size();
  const int generations = job.evo.evolution.generations;
  const double population = job.evo.evolution.population;
  double rows_bytes = 0;
  for (int g = 0; g < generations; ++g) {
    double generation_cpu = 0, generation_evaluations = 0;
    for (const RunSpec& run : runs) {
      const double n = evaluations_in_generation(job, run.condition, g);
      generation_evaluations += n;
      generation_cpu += n * times.at(g);
      const Condition condition = parse_condition(run.condition, job.evo.novelty);
      const double dimension =
          static_cast<double>(stored_descriptor_dimension(run.condition, job.world.descriptors));
      rows_bytes += population *
                    (times.bytes_per_row > 0 ? times.bytes_per_row : kRowBytes + 4.0 * dimension);
      if (condition.uses_novelty()) {
        // k nearest neighbours of every individual among the archive and the population.
        const double growth = archive_growth(job, times, run.condition);
        p.master_seconds +=
            population * (growth * g + population) * dimension * MasterCosts{}.per_novelty_value;
      }
    }
    p.evaluations += generation_evaluations;
    p.cpu_seconds += generation_cpu;
    // Runs advance independently, so the workers share every run's evaluations; a generation
    // still ends with its slowest evaluation, about three times the mean.
    const double busy = std::min<double>(workers, std::max(1.0, generation_evaluations));
    p.wall_seconds += generation_cpu / busy + 3.0 * times.at(g);
  }
  p.wall_seconds += p.master_seconds;
  p.efficiency = p.wall_seconds > 0 ? p.cpu_seconds / (workers * p.wall_seconds) : 0;
  p.worker_memory_bytes = kProcessBytes + kCellBytes * job.world.simulation.max_cells;
  // The master holds every run's archive (with at most a block of slack), the descriptors of
  // its parents and children and their genomes, and while it writes a checkpoint one more copy
  // of that run's archive: the largest counts (measured in docs/mpi-farm.md, "Sizing a job").
  double all_archives = 0, largest_archive = 0, slack_and_populations = 0;
  for (const RunSpec& run : runs) {
    const double dimension =
        static_cast<double>(stored_descriptor_dimension(run.condition, job.world.descriptors));
    const double archive_bytes =
        parse_condition(run.condition, job.evo.novelty).uses_novelty()
            ? 8.0 * dimension * archive_growth(job, times, run.condition) * generations
            : 0.0;
    all_archives += archive_bytes;
    largest_archive = std::max(largest_archive, archive_bytes);
    slack_and_populations += 8.0 * dimension * (kArchiveBlockEntries + 2.0 * population) +
                             2.0 * population * kMemberBytes;
  }
  p.master_memory_bytes =
      kMasterProcessBytes + all_archives + largest_archive + slack_and_populations;
  p.result_bytes = rows_bytes;
  p.checkpoint_bytes = job.output.checkpoints_kept *
                       (static_cast<double>(p.runs) * population * 1000.0 + all_archives);
  if (job.output.trajectory_every > 0) {
    const double trajectories =
        static_cast<double>(p.runs) *
        (std::ceil(static_cast<double>(generations) / job.output.trajectory_every) + 1);
    const double frames =
        job.world.simulation.duration / job.world.simulation.dt / job.output.frame_interval;
    // A champion is usually large: count half of max_cells per frame.
    p.trajectory_bytes =
        trajectories * frames * 0.5 * job.world.simulation.max_cells * kFrameCellBytes;
  }
  return p;
}

}  // namespace benthic
