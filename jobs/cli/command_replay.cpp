// `benthic replay RUN.h5 [--generation G] [--genome ID|best] --out OUT.h5 [--png DIR] ...`: one
// stored genome of a run re-simulated in the run's own world (DESIGN.md, "Store seeds, replay for
// trajectories"): its trajectory, its results, and whether they equal, bit for bit, what the run
// file stored for it. A difference is a determinism bug, so it is the command's failure. The
// replay and the comparison are jobs/analysis/genome_replay; here are the command's options, the
// pictures and movie drawn by the shipped scripts, and the report (text or --json).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "evo/evaluator.hpp"
#include "evo/run.hpp"
#include "io/h5/store_error.hpp"
#include "io/job/job_file.hpp"
#include "io/store/experiment_file.hpp"
#include "io/store/model_revision_check.hpp"
#include "io/store/run_file.hpp"
#include "io/store/trajectory_file.hpp"
#include "jobs/analysis/genome_replay.hpp"
#include "jobs/analysis/stored_genome.hpp"
#include "jobs/cli/cli_checks.hpp"
#include "jobs/cli/commands.hpp"
#include "jobs/cli/descriptors_json.hpp"
#include "jobs/cli/result_text.hpp"
#include "jobs/cli/shipped_scripts.hpp"
#include "jobs/farm/evaluator_factory.hpp"

namespace benthic {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kBest = "best";

struct ReplayArguments {
  std::string run_file;
  int generation = -1;  // -1: the last one stored
  std::string genome = kBest;
  std::string out;
  std::string png;  // "": no pictures
  std::vector<double> times;
  std::string colour = "light";
  bool json = false;
  std::string movie;  // "": none; OUT.mp4 or OUT.gif
  double fps = 12;
};

// The genome a replay is of, as the run file stored it.
using Chosen = StoredGenome;

// As `genome` and `lineage` choose it, from a run of this program's model revision only.
Chosen choose_genome(const ReplayArguments& args) {
  Chosen chosen = choose_stored_genome(args.run_file, args.generation, args.genome);
  require_current_model_revision(chosen.job, args.run_file,
                                 chosen.header.provenance.program_version, "replaying it");
  return chosen;
}

std::string exact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void check_paths(const ReplayArguments& args) {
  namespace fs = std::filesystem;
  const fs::path out(args.out);
  if (out.extension() != ".h5")
    throw CLI::ValidationError("--out", "'" + args.out + "' must end in .h5");
  if (fs::exists(args.run_file) && fs::exists(out) && fs::equivalent(args.run_file, out))
    throw CLI::ValidationError("--out", "'" + args.out + "' is the run file itself");
  const fs::path movie(args.movie);
  if (!args.movie.empty() && movie.extension() != ".mp4" && movie.extension() != ".gif")
    throw CLI::ValidationError("--movie", "'" + args.movie + "' must end in .mp4 or .gif");
}

// The movie, made by jobs/scripts/organism_movie.py from the trajectory just written.
std::string make_movie(const ReplayArguments& args) {
  const std::string command = python_script_command("organism_movie.py") + " '" + args.out +
                              "' --out '" + args.movie + "' --fps " + exact(args.fps) +
                              (args.colour == "light" ? "" : " --colour " + args.colour);
  if (std::system((command + " >&2").c_str()) != 0)
    throw std::runtime_error("the movie script failed: " + command);
  return args.movie;
}

// Draws the pictures with jobs/scripts/draw_organism.py, which names every file it wrote on a line
// "wrote PATH"; its other output goes to stderr so that --json's stdout stays JSON.
std::vector<std::string> draw_pictures(const ReplayArguments& args) {
  std::string command = python_script_command("draw_organism.py") + " '" + args.out + "' --out '" +
                        args.png + "' --colour " + args.colour;
  if (!args.times.empty()) {
    command += " --times ";
    for (std::size_t i = 0; i < args.times.size(); ++i)
      command += (i ? "," : "") + exact(args.times[i]);
  }
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot start the drawing script: " + command);
  std::vector<std::string> written;
  std::string line;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) {
    line += buffer;
    if (line.empty() || line.back() != '\n') continue;
    line.pop_back();
    const std::string prefix = "wrote ";
    if (line.rfind(prefix, 0) == 0) written.push_back(line.substr(prefix.size()));
    line.clear();
  }
  if (pclose(pipe.release()) != 0)
    throw std::runtime_error("the drawing script failed: " + command);
  return written;
}

// The replay, and the pictures and the movie drawn from its trajectory when asked for.
Replay replay(const ReplayArguments& args, const Chosen& chosen) {
  Replay r = replay_stored_genome(chosen, args.run_file, args.out);
  if (!args.png.empty()) r.pictures = draw_pictures(args);
  if (!args.movie.empty()) r.movie = make_movie(args);
  return r;
}

Json evaluation_json(const Evaluation& e) {
  return {{"survival", e.survival},
          {"failed", e.failed},
          {"failure_reason", e.failure_reason},
          {"descriptor", e.descriptor}};
}

Json report_json(const ReplayArguments& args, const Chosen& c, const Replay& r) {
  const Evaluation& stored = c.individual.evaluation;
  const SimulationResult& t = r.traced;
  const JobParams& job = c.job;
  Json j;
  j["run_file"] = args.run_file;
  j["run"] = c.header.spec.name();
  j["condition"] = c.header.spec.condition;
  j["generation"] = c.generation;
  j["genome_id"] = value_of(c.individual.id);
  j["chosen"] = c.best ? "best" : "id";
  j["preset"] = enum_name(job.preset);
  j["world_seed"] = job.world.simulation.seed;
  j["descriptor"] = std::string(shape_of(r.descriptor).name);
  j["replayed"] = evaluation_json(r.evaluation);
  j["stored"] = evaluation_json(stored);
  j["stored"]["needs_evaluation"] = c.individual.needs_evaluation;
  j["stored"]["result_source"] = value_of(c.individual.result_source);
  j["trajectory_simulation"] = {
      {"survival", t.survival},
      {"stop", enum_name(t.stop)},
      {"failed", t.failed},
      {"failure", t.failure},
      {"steps", t.steps},
      {"max_cells", t.max_cells},
      {"descriptors", descriptors_json(job.world.descriptors, t.descriptors)}};
  j["match"] = {{"survival", r.survival_matches(stored)},
                {"descriptor", r.descriptor_matches(stored)},
                {"failure", r.failure_matches(stored)},
                {"trajectory_simulation", r.trace_agrees()}};
  j["identical"] = r.identical(stored);
  j["trajectory"] = {{"h5", args.out},
                     {"xdmf", xdmf_path(args.out).string()},
                     {"frames", r.frames},
                     {"frame_interval", std::max(1, job.output.frame_interval)}};
  j["pictures"] = r.pictures;
  if (!r.movie.empty()) j["movie"] = r.movie;
  return j;
}

const char* verdict(bool same) {
  return same ? "identical" : "DIFFERENT";
}

void print_text(std::ostream& out, const ReplayArguments& args, const Chosen& c, const Replay& r) {
  const Evaluation& stored = c.individual.evaluation;
  const SimulationResult& t = r.traced;
  const JobParams& job = c.job;
  out << "replay     genome " << value_of(c.individual.id) << " of generation " << c.generation
      << " of run " << c.header.spec.name() << " (" << args.run_file << ")\n";
  if (c.best) out << "           the best: highest stored survival, the first on ties\n";
  if (!c.individual.needs_evaluation)
    out << "           (its stored results were reused from genome "
        << value_of(c.individual.result_source) << ", an identical one)\n";
  out << "world      the run's job: " << enum_name(job.preset) << " preset, world seed "
      << job.world.simulation.seed << "\n"
      << "survival   " << fixed(t.survival, 4) << " (stop: " << enum_name(t.stop) << "), "
      << t.steps << " steps\n";
  if (t.failed) out << "failed     " << t.failure << "\n";
  const Descriptors& d = t.descriptors;
  out << "max cells  " << t.max_cells << "\n"
      << "Nm0        " << nm0_text(d) << "\n"
      << "Nm1        (cells, min y / 40) at t =";
  for (double time : job.world.descriptors.snapshot_times) out << " " << time;
  out << ":";
  for (std::size_t s = 0; s < kSnapshots; ++s)
    out << " (" << d.nm1[2 * s] << ", " << fixed(d.nm1[2 * s + 1], 3) << ")";
  double sum = 0;
  for (double v : d.nm2) sum += v;
  out << "\nNm2        " << kSnapshots << " images of " << job.world.descriptors.image_size << "x"
      << job.world.descriptors.image_size << " pixels, sum " << fixed(sum, 3) << "\n";

  out << "compared with the run file, bit for bit:\n";
  out << "  survival    replayed " << exact(r.evaluation.survival) << ", stored "
      << exact(stored.survival) << ": " << verdict(r.survival_matches(stored)) << "\n";
  out << "  descriptor  " << shape_of(r.descriptor).name << ", " << r.evaluation.descriptor.size()
      << " values replayed, " << stored.descriptor.size()
      << " stored: " << verdict(r.descriptor_matches(stored));
  if (const auto i = first_difference(r.evaluation.descriptor, stored.descriptor)) {
    out << " (first at [" << *i << "]: replayed "
        << (*i < r.evaluation.descriptor.size() ? exact(r.evaluation.descriptor[*i]) : "-")
        << ", stored " << (*i < stored.descriptor.size() ? exact(stored.descriptor[*i]) : "-")
        << ")";
  }
  out << "\n  failed      replayed " << (r.evaluation.failed ? "yes" : "no") << ", stored "
      << (stored.failed ? "yes" : "no") << ": " << verdict(r.failure_matches(stored)) << "\n";
  if (!r.failure_matches(stored))
    out << "              replayed reason '" << r.evaluation.failure_reason << "', stored '"
        << stored.failure_reason << "'\n";
  out << "  recording   the trajectory's simulation "
      << (r.trace_agrees() ? "gives the same results" : "DIFFERS from the evaluation") << "\n";
  out << (r.identical(stored) ? "result     identical: the replay reproduces the stored evaluation"
                              : "result     DIFFERENT: a determinism bug")
      << "\n";
  out << "trajectory " << args.out << " (" << r.frames << " frames, every "
      << std::max(1, job.output.frame_interval) << " steps), " << xdmf_path(args.out).string()
      << "\n";
  for (const std::string& picture : r.pictures) out << "picture    " << picture << "\n";
  if (!r.movie.empty()) out << "movie      " << r.movie << "\n";
}

// "best" or a genome id.
std::string genome_choice(const std::string& text) {
  if (text == kBest) return "";
  if (!text.empty() && text.size() <= 19 &&
      std::all_of(text.begin(), text.end(), [](char ch) { return ch >= '0' && ch <= '9'; }) &&
      std::stoull(text) > 0)
    return "";
  return "'" + text + "' is neither `best` nor a genome id (a positive integer)";
}

}  // namespace

void add_replay_command(CLI::App& app, const Console& console) {
  CLI::App* command = app.add_subcommand(
      "replay", "re-simulate a stored genome: its trajectory, pictures, and a bit-for-bit check");
  command->footer(
      "Re-simulate a genome stored in a run file: its trajectory (frames for ParaView), optionally "
      "pictures of the organism, and a check that the replay reproduces the stored survival and "
      "descriptor bit for bit.\n\n"
      "Reads the genome of one individual of a run file written by `benthic run` "
      "(DIR/runs/<run>.h5), by default the best of the last generation stored: the highest "
      "stored survival, the first in population order on ties (the individual the run's own "
      "trajectories are of). It is simulated in the world of the job the run file stores, with "
      "the same world seed and guards, exactly as the run's evaluator did (an evaluation is a "
      "pure function of the world parameters and the genome: its random streams are keyed by "
      "the world seed, the genome's hash and cell ids), then once more with a recorder writing "
      "OUT.h5 and OUT.xmf (a frame every output.frame_interval steps, and the final state; the "
      "format of DIR/trajectories, docs/hdf5-schema.md). Prints the replay's survival, stop "
      "reason, largest number of cells and descriptors, and the values the run file stored "
      "(survival, the run's descriptor: Nm0 for the survival and nm0 conditions, Nm1 for nm1, Nm2 "
      "for nm2; the "
      "failure flag and reason), saying whether they are identical. Exit status 1 when they "
      "are not: that is a determinism bug (or an evaluation stopped by the wall-clock budget "
      "guards.wall_seconds, which depends on the machine). --png draws, for each time, the side "
      "view (x-y, y up, the ground y = 0 marked) and the top view (x-z) of the organism with "
      "jobs/scripts/draw_organism.py (run by $BENTHIC_PYTHON, else the first python3 on PATH with "
      "matplotlib and h5py, else /usr/bin/python3); each time is drawn from "
      "the frame nearest to it.\n"
      "Examples:\n"
      "  benthic replay results/quick/runs/nm0-1.h5 --out best.h5\n"
      "  benthic replay results/quick/runs/nm0-1.h5 --generation 0 --genome 3 --out g3.h5 --json\n"
      "  benthic replay results/quick/runs/nm1-2.h5 --out best.h5 --png pictures --times 10,50,100 "
      "--colour state");
  auto args = std::make_shared<ReplayArguments>();
  command->add_option("RUN", args->run_file, "the run file, e.g. results/quick/runs/nm0-1.h5")
      ->required();
  command
      ->add_option("--generation", args->generation,
                   "the generation whose individual is replayed (default: the last one stored)")
      ->check(non_negative_number())
      ->type_name("G");
  command
      ->add_option("--genome", args->genome,
                   "`best` (default: the highest stored survival, the first in population order "
                   "on ties) or the id of a genome of that generation")
      ->check(genome_choice)
      ->type_name("ID|best");
  command->add_option("--out", args->out, "the trajectory file to write, OUT.h5 (OUT.xmf beside)")
      ->required()
      ->type_name("OUT.h5");
  command
      ->add_option("--png", args->png,
                   "also draw one PNG per time into this directory (made if missing), named "
                   "OUT-tTIME.png")
      ->type_name("DIR");
  command
      ->add_option("--times", args->times,
                   "the times of the pictures, comma-separated (default: four evenly spaced "
                   "frames, up to the last one with cells)")
      ->delimiter(',')
      ->check(non_negative_number())
      ->type_name("T1,T2,...");
  command
      ->add_option("--colour", args->colour,
                   "what the pictures' colours show: light, nutrient (the cells' energy levels), "
                   "state (quiescent or growing) or place (in the mud or the water); default "
                   "light")
      ->check(CLI::IsMember({"light", "nutrient", "state", "place"}));
  command
      ->add_option(
          "--movie", args->movie,
          "also make a movie of the development (every frame, fixed axes, the time in "
          "the corner; cells depth-shaded, orange in the mud, blue in the water, or "
          "coloured by --colour state|nutrient) with jobs/scripts/organism_movie.py and ffmpeg")
      ->type_name("OUT.mp4|OUT.gif");
  command->add_option("--fps", args->fps, "the movie's frames per second (default 12)")
      ->check(CLI::PositiveNumber);
  command->add_flag("--json", args->json,
                    "print one JSON object instead: the individual, the replayed and stored "
                    "evaluations, the trajectory simulation's full results, what matches, the "
                    "files written");
  command->callback([args, console] {
    check_paths(*args);
    if (!args->times.empty() && args->png.empty())
      throw CLI::ValidationError("--times", "needs --png (the times are those of the pictures)");
    const Chosen chosen = choose_genome(*args);
    const Replay result = replay(*args, chosen);
    if (args->json)
      console.out << report_json(*args, chosen, result).dump(2) << "\n";
    else
      print_text(console.out, *args, chosen, result);
    if (!result.identical(chosen.individual.evaluation))
      throw std::runtime_error("the replay of genome " +
                               std::to_string(value_of(chosen.individual.id)) +
                               " differs from the run file's stored evaluation (see above)");
  });
}

}  // namespace benthic
