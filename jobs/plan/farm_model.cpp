#include "jobs/plan/farm_model.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <queue>
#include <stdexcept>

#include "engine/core/random.hpp"
#include "evo/condition.hpp"
#include "jobs/store/experiment.hpp"
#include "jobs/store/experiment_store.hpp"

namespace benthic {
namespace {

struct Worker {
  int computing = -1;  // the run of the task it computes, -1 when idle
  int next = -1;       // the run of the task it holds next, -1 for none
};

struct RunProgress {
  int generation = 0;
  long outstanding = 0;  // results of this generation not yet handled
  double archive = 0;
  double descriptor_values = 0;
  bool novelty = false;
  std::string condition;
};

class EvaluationDraws {
 public:
  EvaluationDraws(const EvaluationTimeModel& times, std::uint64_t seed)
      : times_(times), rng_(seed, Purpose::farm_model) {}
  double draw(int generation) {
    if (!times_.samples.empty()) {
      const auto& pool =
          times_.samples[std::min<std::size_t>(generation, times_.samples.size() - 1)];
      if (!pool.empty()) return pool[rng_.below(pool.size())];
    }
    // Log-normal with sigma 1 and the model's mean: mu = ln(mean) - 1/2.
    const double mean = std::max(1e-9, times_.at(generation));
    return std::exp(std::log(mean) - 0.5 + rng_.normal());
  }

 private:
  const EvaluationTimeModel& times_;
  RandomStream rng_;
};

}  // namespace

FarmPrediction simulate_farm(const JobParams& job, const EvaluationTimeModel& times, int workers,
                             const MasterCosts& costs, std::uint64_t seed) {
  if (workers < 1) throw std::invalid_argument("the farm needs at least one worker");
  const std::vector<RunSpec> specs = expand_runs(job.experiment);
  const int generations = job.evo.evolution.generations;
  const double population = job.evo.evolution.population;
  EvaluationDraws draws(times, seed);

  std::vector<RunProgress> runs(specs.size());
  std::deque<int> queue;  // tasks waiting, by run
  const auto enqueue_generation = [&](std::size_t r) {
    const long n =
        std::lround(evaluations_in_generation(job, runs[r].condition, runs[r].generation));
    runs[r].outstanding = n;
    for (long k = 0; k < n; ++k) queue.push_back(static_cast<int>(r));
  };
  for (std::size_t r = 0; r < specs.size(); ++r) {
    runs[r].condition = specs[r].condition;
    runs[r].novelty = parse_condition(specs[r].condition, job.evo.novelty).uses_novelty();
    runs[r].descriptor_values =
        static_cast<double>(stored_descriptor_dimension(specs[r].condition, job.world.descriptors));
    enqueue_generation(r);
  }

  std::vector<Worker> pool(static_cast<std::size_t>(workers));
  using Event = std::pair<double, int>;  // (finish time, worker)
  std::priority_queue<Event, std::vector<Event>, std::greater<>> events;
  std::vector<int> idle, room;  // workers with nothing, and computing with no next task
  for (int w = workers - 1; w >= 0; --w) idle.push_back(w);
  FarmPrediction p;
  p.workers = workers;
  double master_free = 0, master_busy = 0;

  const auto start = [&](int w, int run, double at) {
    pool[w].computing = run;
    const double seconds = draws.draw(runs[run].generation);
    p.worker_seconds += seconds;
    events.push({at + seconds, w});
  };
  // The master hands queued tasks to every worker with room: idle ones start at once, busy ones
  // get the next task to hold (two per worker, as MpiEvaluator does).
  const auto dispatch = [&](double at) {
    while (!queue.empty() && !idle.empty()) {
      const int w = idle.back();
      idle.pop_back();
      start(w, queue.front(), at);
      queue.pop_front();
      room.push_back(w);
    }
    // The next task is handed out only while the queue holds one for every worker, so that near
    // the end of a generation no task waits behind another while a worker is idle.
    while (queue.size() >= static_cast<std::size_t>(workers) && !room.empty()) {
      const int w = room.back();
      room.pop_back();
      if (pool[w].computing < 0 || pool[w].next >= 0) continue;  // stale entry
      pool[w].next = queue.front();
      queue.pop_front();
    }
  };
  dispatch(0);
  while (!events.empty()) {
    const auto [t, w] = events.top();
    events.pop();
    const int run = pool[w].computing;
    if (pool[w].next >= 0) {
      const int next = pool[w].next;
      pool[w].next = -1;
      start(w, next, t);
      room.push_back(w);
    } else {
      pool[w].computing = -1;
      idle.push_back(w);
    }
    // The master handles results in the order they arrive.
    const double begin = std::max(t, master_free);
    double cost = costs.per_result;
    RunProgress& r = runs[run];
    if (--r.outstanding == 0) {
      cost += costs.per_generation;
      if (r.novelty)
        cost +=
            costs.per_novelty_value * population * (r.archive + population) * r.descriptor_values;
      r.archive += archive_growth(job, times, r.condition);
      if (++r.generation < generations) enqueue_generation(static_cast<std::size_t>(run));
    }
    master_free = begin + cost;
    master_busy += cost;
    dispatch(master_free);
  }
  p.wall_seconds = master_free;
  p.efficiency = p.wall_seconds > 0 ? p.worker_seconds / (workers * p.wall_seconds) : 0;
  p.master_utilisation = p.wall_seconds > 0 ? master_busy / p.wall_seconds : 0;
  return p;
}

}  // namespace benthic
