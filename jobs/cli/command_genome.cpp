// `benthic genome RUN.h5 [--generation G] [--id ID|best] [--out FILE] [--job-out JOB.toml]`: one
// stored genome as a genome file (docs/genome-file.md) that `benthic simulate` takes as it is,
// with the run's job beside it so that the simulation reproduces the stored survival.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "io/genome/genome_file.hpp"
#include "io/job/job_file.hpp"
#include "jobs/analysis/stored_genome.hpp"
#include "jobs/cli/commands.hpp"

namespace benthic {
namespace {

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, std::string>& out) {
  if (j.is_object())
    for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
  else
    out[prefix] = j.dump();
}

// The keys of the world and guards (what `benthic simulate` takes from a job) in which `job`
// differs from its preset's defaults: none, and simulate reproduces the run without --job.
std::vector<std::string> world_differences(const JobParams& job) {
  const ResolvedJob defaults =
      parse_job("", "the preset's defaults", {"preset=" + std::string(enum_name(job.preset))});
  std::map<std::string, std::string> mine, theirs;
  flatten(nlohmann::json::parse(job_to_json(job)), "", mine);
  flatten(nlohmann::json::parse(job_to_json(defaults.params)), "", theirs);
  std::vector<std::string> keys;
  for (const auto& [k, v] : mine) {
    const bool bookkeeping = k.rfind("evolution.", 0) == 0 || k.rfind("novelty.", 0) == 0 ||
                             k.rfind("experiment.", 0) == 0 || k.rfind("output.", 0) == 0;
    if (!bookkeeping && (!theirs.count(k) || theirs[k] != v)) keys.push_back(k);
  }
  return keys;
}

}  // namespace

void add_genome_command(CLI::App& app, const Console& console) {
  struct Options {
    std::string run_file;
    int generation = -1;
    std::string id = "best";
    std::string out;
    std::string job_out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("genome", "write a stored genome as a genome file for `benthic simulate`");
  command->footer(
      "Write one genome of a run file as a benthic genome file (JSON, docs/genome-file.md) on "
      "the standard output or --out: by default the best of the last generation stored (the "
      "highest stored survival, the first in population order on ties: the genome `benthic "
      "replay` and the run's trajectories choose). Its `origin` names the run file, run, "
      "generation, genome id and the stored survival and descriptor. The run's world is its "
      "job's: --job-out writes the job as TOML, and `benthic simulate GENOME --job JOB.toml` "
      "then reproduces the stored survival bit for bit.\n"
      "Examples:\n"
      "  benthic genome results/paper/runs/nm0-1.h5 > best.json\n"
      "  benthic genome results/paper/runs/nm0-1.h5 --generation 10 --id 1234 --out g.json "
      "--job-out paper-job.toml\n"
      "  benthic simulate g.json --job paper-job.toml");
  command->add_option("RUN", o->run_file, "the run file, e.g. results/quick/runs/nm0-1.h5")
      ->required();
  command->add_option("--generation", o->generation, "the generation (default: the last stored)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("G");
  command
      ->add_option("--id,--genome", o->id,
                   "`best` (default) or the id of a genome of that generation")
      ->type_name("ID|best");
  command->add_option("--out", o->out, "write the genome here instead of the standard output")
      ->type_name("FILE.json");
  command->add_option("--job-out", o->job_out, "also write the run's job here (TOML)")
      ->type_name("JOB.toml");
  command->callback([o, console] {
    const StoredGenome chosen = choose_stored_genome(o->run_file, o->generation, o->id);
    const Individual& ind = chosen.individual;
    nlohmann::json origin{{"run_file", o->run_file},
                          {"experiment", chosen.header.experiment},
                          {"run", chosen.header.spec.name()},
                          {"condition", chosen.header.spec.condition},
                          {"seed", chosen.header.spec.seed},
                          {"generation", chosen.generation},
                          {"genome_id", value_of(ind.id)},
                          {"chosen", chosen.best ? "best" : "id"},
                          {"survival", ind.evaluation.survival},
                          {"descriptor", ind.evaluation.descriptor}};
    const std::string text = genome_to_json(ind.genome, origin);
    if (o->out.empty()) {
      console.out << text;
    } else {
      std::ofstream file(o->out);
      file << text;
      if (!file.flush()) throw std::runtime_error(o->out + ": cannot write");
    }
    if (!o->job_out.empty()) {
      std::ofstream file(o->job_out);
      file << job_to_toml(chosen.job);
      if (!file.flush()) throw std::runtime_error(o->job_out + ": cannot write");
    }
    console.err << "benthic genome: genome " << value_of(ind.id) << " of generation "
                << chosen.generation << " of run " << chosen.header.spec.name()
                << ", stored survival " << exact_survival(ind.evaluation.survival) << '\n';
    const std::vector<std::string> differing = world_differences(chosen.job);
    const std::string genome_file = o->out.empty() ? "GENOME.json" : o->out;
    if (differing.empty()) {
      console.err << "benthic genome: the run's world is the " << enum_name(chosen.job.preset)
                  << " preset's: `benthic simulate " << genome_file
                  << "` reproduces the stored survival as it is\n";
    } else {
      std::string keys;
      for (std::size_t k = 0; k < differing.size() && k < 5; ++k)
        keys += (k ? ", " : "") + differing[k];
      if (differing.size() > 5) keys += ", ...";
      console.err << "benthic genome: the run's world differs from the preset's defaults (" << keys
                  << "): `benthic simulate " << genome_file << " --job "
                  << (o->job_out.empty() ? "JOB.toml" : o->job_out)
                  << "` reproduces the stored survival"
                  << (o->job_out.empty() ? " (write JOB.toml with --job-out)" : "") << '\n';
    }
  });
}

}  // namespace benthic
