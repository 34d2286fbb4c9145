// `benthic simulate GENOME.json [--job JOB.toml] [--preset NAME] [--set k=v]... [--json]
// [--record OUT.h5] [--noise-seeds LIST]`: one evaluation of one genome, its survival, stop
// reason and descriptors (SPEC.md §1, §7), with --record its trajectory, and with --noise-seeds
// the distribution of its outcome over noise draws (SPEC §8).
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/world/simulate.hpp"
#include "evo/generation_stats.hpp"
#include "io/genome/genome_file.hpp"
#include "io/job/job_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/cli/descriptors_json.hpp"
#include "jobs/cli/result_text.hpp"
#include "jobs/cli/seed_list.hpp"
#include "jobs/store/trajectory_recording.hpp"

namespace benthic {
namespace {

struct SimulateArguments {
  std::string genome;
  std::string job;  // empty: the preset's defaults
  std::string preset;
  std::vector<std::string> overrides;
  bool json = false;
  std::string record;       // empty: no trajectory
  std::string noise_seeds;  // empty: the world's own noise seed (or its noise_draws seeds)
};

// The world the genome is evaluated in: the job file's, or the defaults of a TOML text that only
// names the preset, so that both go through the same resolution and validation.
ResolvedJob resolve_world(const SimulateArguments& args) {
  std::vector<std::string> overrides;
  // --preset is `--set preset=NAME` first, so that an explicit --set still wins over it.
  if (!args.preset.empty()) overrides.push_back("preset=" + args.preset);
  overrides.insert(overrides.end(), args.overrides.begin(), args.overrides.end());
  if (!args.job.empty()) return load_job(args.job, overrides);
  return parse_job("", "command line", overrides);
}

// One image of Nm2 in a few numbers: how many pixels the organism covers, the largest pixel and
// the sum of all pixels (the cells the image saw, weighted by the pixels they cover).
std::string image_summary(std::span<const double> image) {
  const auto covered = std::count_if(image.begin(), image.end(), [](double v) { return v > 0; });
  double largest = 0, sum = 0;
  for (double v : image) largest = std::max(largest, v), sum += v;
  char text[96];
  std::snprintf(text, sizeof text, "%9td %9.2f %9.1f", covered, largest, sum);
  return text;
}

// Nm1 and the Nm2 summary, one line per snapshot.
void print_snapshots(std::ostream& out, const DescriptorParams& params, const Descriptors& d) {
  const int side = params.image_size;
  const std::size_t pixels = static_cast<std::size_t>(side) * side;
  out << "snapshots  Nm1 (cells, min y / 40) and Nm2 (" << side << "x" << side
      << " images: covered pixels, largest pixel, sum)\n";
  char text[96];
  for (std::size_t s = 0; s < kSnapshots; ++s) {
    const double count = d.nm1[2 * s];
    if (count == kUnreachedSnapshotCount)
      std::snprintf(text, sizeof text, "  t=%-7g %16s", params.snapshot_times[s], "not reached");
    else
      std::snprintf(text, sizeof text, "  t=%-7g %6g %9.3f", params.snapshot_times[s], count,
                    d.nm1[2 * s + 1]);
    out << text;
    if (d.nm2.size() >= (s + 1) * pixels)
      out << "   " << image_summary(std::span(d.nm2).subspan(s * pixels, pixels));
    out << "\n";
  }
}

void print_text(std::ostream& out, const SimulateArguments& args, const JobParams& job,
                const SimulationResult& r) {
  const Descriptors& d = r.descriptors;
  out << "genome     " << args.genome << "\n"
      << "world      " << (args.job.empty() ? "the preset's defaults" : "job " + args.job) << ", "
      << enum_name(job.preset) << " preset, world seed " << job.world.simulation.seed << "\n"
      << "survival   " << fixed(r.survival, 4) << " (stop: " << enum_name(r.stop) << ")\n";
  if (r.failed) out << "failed     " << r.failure << "\n";
  out << "steps      " << r.steps << "\n"
      << "max cells  " << r.max_cells << "\n"
      << "Nm0        " << nm0_text(d) << "\n";
  print_snapshots(out, job.world.descriptors, d);
  out << "wall time  " << fixed(r.wall_seconds, 3) << " s\n";
}

nlohmann::ordered_json result_json(const SimulateArguments& args, const LoadedGenome& genome,
                                   const JobParams& job, const SimulationResult& r) {
  nlohmann::ordered_json j;
  j["genome"] = args.genome;
  j["genome_format"] = genome.format == GenomeFormat::benthic ? "benthic" : "original-2016";
  j["warnings"] = genome.warnings;
  j["job"] = args.job.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(args.job);
  j["overrides"] = args.overrides;
  j["preset"] = enum_name(job.preset);
  j["world_seed"] = job.world.simulation.seed;
  j["survival"] = r.survival;
  j["stop"] = enum_name(r.stop);
  j["failed"] = r.failed;
  j["failure"] = r.failure;
  j["steps"] = r.steps;
  j["max_cells"] = r.max_cells;
  j["descriptors"] = descriptors_json(job.world.descriptors, r.descriptors);
  j["wall_seconds"] = r.wall_seconds;
  return j;
}

// The noise seeds to draw: --noise-seeds, else world.noise_draws seeds from world.noise_seed
// when it asks for more than one, else none (a single evaluation).
std::vector<std::int64_t> noise_seeds_to_draw(const SimulateArguments& args,
                                              const SimulationParams& w) {
  if (!args.noise_seeds.empty()) return parse_seed_list(args.noise_seeds);
  std::vector<std::int64_t> seeds;
  if (w.noise_draws > 1)
    for (int k = 0; k < w.noise_draws; ++k) seeds.push_back(w.noise_seed + k);
  return seeds;
}

struct DrawSummary {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
};

DrawSummary summarise(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return {values.front(), quantile(values, 0.25), quantile(values, 0.5), quantile(values, 0.75),
          values.back()};
}

// One evaluation per noise seed, and the distribution of survival and of the largest number of
// cells over them (SPEC 8: under birth_position, how lucky the default draw was).
void simulate_noise_draws(const Console& console, const SimulateArguments& args,
                          const JobParams& job, const Genome& genome,
                          const std::vector<std::int64_t>& seeds) {
  std::vector<SimulationResult> results;
  std::vector<double> survival, cells;
  for (std::int64_t seed : seeds) {
    WorldParams world = job.world;
    world.simulation.noise_seed = seed;
    results.push_back(simulate(world, genome, nullptr, job.guards));
    survival.push_back(results.back().survival);
    cells.push_back(results.back().max_cells);
  }
  const DrawSummary s = summarise(survival), c = summarise(cells);
  if (args.json) {
    nlohmann::ordered_json j;
    j["genome"] = args.genome;
    j["preset"] = enum_name(job.preset);
    j["world_seed"] = job.world.simulation.seed;
    j["noise_keying"] = enum_name(job.world.simulation.noise_keying);
    nlohmann::ordered_json draws = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < seeds.size(); ++i)
      draws.push_back({{"noise_seed", seeds[i]},
                       {"survival", results[i].survival},
                       {"stop", enum_name(results[i].stop)},
                       {"steps", results[i].steps},
                       {"max_cells", results[i].max_cells},
                       {"failed", results[i].failed},
                       {"failure", results[i].failure}});
    j["draws"] = draws;
    const auto summary = [](const DrawSummary& d) {
      return nlohmann::ordered_json{
          {"min", d.min}, {"q1", d.q1}, {"median", d.median}, {"q3", d.q3}, {"max", d.max}};
    };
    j["survival"] = summary(s);
    j["max_cells"] = summary(c);
    console.out << j.dump(2) << "\n";
    return;
  }
  console.out << "genome      " << args.genome << "\n"
              << "world       " << (args.job.empty() ? "the preset's defaults" : "job " + args.job)
              << ", " << enum_name(job.preset) << " preset, world seed "
              << job.world.simulation.seed << ", noise keying "
              << enum_name(job.world.simulation.noise_keying) << "\n"
              << "noise seed    survival  stop            steps  max cells\n";
  char line[160];
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    std::snprintf(line, sizeof line, "%10lld  %10.4f  %-14s %6d  %9d%s\n",
                  static_cast<long long>(seeds[i]), results[i].survival,
                  enum_name(results[i].stop).data(), results[i].steps, results[i].max_cells,
                  results[i].failed ? "  (failed)" : "");
    console.out << line;
  }
  std::snprintf(line, sizeof line,
                "survival over %zu draws: median %.4f, quartiles %.4f-%.4f, range %.4f-%.4f\n",
                seeds.size(), s.median, s.q1, s.q3, s.min, s.max);
  console.out << line;
  std::snprintf(line, sizeof line,
                "max cells over %zu draws: median %g, quartiles %g-%g, range %g-%g\n", seeds.size(),
                c.median, c.q1, c.q3, c.min, c.max);
  console.out << line;
}

}  // namespace

void add_simulate_command(CLI::App& app, const Console& console) {
  CLI::App* command = app.add_subcommand(
      "simulate", "evaluate one genome: its survival, stop reason, cells and descriptors");
  command->footer(
      "Develops the genome's organism from its seed until it dies, exceeds world.max_cells or "
      "outlives world.duration (SPEC.md 1), in the world of the job file, or of the preset's "
      "defaults without one, --set applied last. Prints the survival time and why the run "
      "stopped, the largest number of cells, the descriptors Nm0 and Nm1 and a summary of the "
      "Nm2 images (covered pixels, largest pixel, sum per snapshot), the number of steps and the "
      "wall time; --json prints all of it with the full descriptors. The job's [guards] are the "
      "evaluation's budgets: a run over budget is reported as failed (exit status 0 still: the "
      "evaluation itself is the result). Warnings of the genome import (a dropped bias input) go "
      "to stderr. The result is a pure function of the genome and the world (world.seed "
      "included); only the wall time varies.\n"
      "Examples:\n"
      "  benthic simulate tests/data/genomes/small_paper.json\n"
      "  benthic simulate best.json --job jobs/paper.toml --set world.seed=7 --json\n"
      "  benthic simulate grn_2016.txt --preset original-2016\n"
      "  benthic simulate grn_2016.txt --preset original-2016 --noise-seeds 1-10\n"
      "  benthic simulate best.json --record best.h5 --set output.frame_interval=15");
  auto args = std::make_shared<SimulateArguments>();
  command
      ->add_option("GENOME", args->genome,
                   "the genome file: benthic JSON (docs/genome-file.md) or a 2016 GRN file")
      ->required();
  command->add_option("--job", args->job,
                      "the job file (TOML) whose world the genome lives in; default: the world of "
                      "the preset's defaults");
  command
      ->add_option("--preset", args->preset,
                   "the preset the world starts from: paper (default) or original-2016; with "
                   "--job it replaces the file's preset (as --set preset=NAME)")
      ->type_name("NAME");
  command
      ->add_option("--set", args->overrides,
                   "override one key of the world or guards: SECTION.KEY=VALUE, the value written "
                   "as in TOML (--set world.seed=7, --set guards.max_steps=1000); repeatable, it "
                   "wins over the job file and --preset")
      ->type_name("SECTION.KEY=VALUE")
      ->allow_extra_args(false);
  command->add_flag("--json", args->json,
                    "print one JSON object instead: the genome, the world (preset, seed, job, "
                    "overrides), the import warnings, the result and the full Nm0, Nm1 and Nm2");
  command
      ->add_option("--record", args->record,
                   "also write the organism's development to this HDF5 trajectory, a frame every "
                   "output.frame_interval steps, with an XDMF file beside it for ParaView "
                   "(docs/hdf5-schema.md, \"Trajectory files\")")
      ->type_name("OUT.h5");
  command
      ->add_option("--noise-seeds", args->noise_seeds,
                   "evaluate once per noise seed and print the distribution of survival and "
                   "largest cell count over the draws (SPEC 8: world.noise_seed; 0 is the 2016 "
                   "program's draw): a list such as 1-10 or 0,3,7-9. Without it, a world with "
                   "world.noise_draws > 1 draws those seeds")
      ->type_name("LIST");
  command->callback([args, console] {
    const ResolvedJob job = resolve_world(*args);
    const JobParams& p = job.params;
    const LoadedGenome genome = load_genome(args->genome, p.world.grn);
    for (const std::string& warning : genome.warnings)
      console.err << "benthic simulate: warning: " << warning << "\n";
    const std::vector<std::int64_t> seeds = noise_seeds_to_draw(*args, p.world.simulation);
    if (!seeds.empty()) {
      if (!args->record.empty())
        throw std::invalid_argument(
            "--record writes one trajectory: it cannot be combined with several noise draws "
            "(--noise-seeds or world.noise_draws > 1); record one with --set world.noise_seed=N");
      simulate_noise_draws(console, *args, p, genome.genome, seeds);
      return;
    }
    const EvaluationBudget& budget = p.guards;
    SimulationResult result;
    if (args->record.empty()) {
      result = simulate(p.world, genome.genome, nullptr, budget);
    } else {
      // The recorder only reads the world: the result is the same as without it.
      TrajectoryInfo info;
      info.job_json = job_to_json(p);
      info.genome_json = genome_to_json(genome.genome, {{"genome_file", args->genome}});
      info.program_version = BENTHIC_VERSION;
      result = record_trajectory(args->record, p.world, genome.genome, p.output.frame_interval,
                                 info, budget);
    }
    if (args->json) {
      nlohmann::ordered_json j = result_json(*args, genome, p, result);
      if (!args->record.empty())
        j["trajectory"] = {{"h5", args->record}, {"xdmf", xdmf_path(args->record).string()}};
      console.out << j.dump(2) << "\n";
    } else {
      print_text(console.out, *args, p, result);
      if (!args->record.empty())
        console.out << "trajectory  " << args->record
                    << " (ParaView: " << xdmf_path(args->record).string() << ")\n";
    }
  });
}

}  // namespace benthic
