// One member of a run's population: its genome, its identity and lineage, and its results
// (SPEC.md §7; DESIGN.md "Strong ids"). The generation loop fills `evaluation` and `novelty`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/param_info.hpp"
#include "engine/grn/genome.hpp"

namespace benthic {

// A genome's identity within a run, assigned in order from a run-level counter that starts at 1.
enum class GenomeId : std::uint64_t {};
inline constexpr GenomeId kNoGenome{0};

constexpr std::uint64_t value_of(GenomeId id) {
  return static_cast<std::uint64_t>(id);
}
constexpr GenomeId operator+(GenomeId id, std::uint64_t offset) {
  return GenomeId{value_of(id) + offset};
}

// The operator that made an individual (stored with its lineage).
enum class Operator { initial, copy, mutation, crossover, crossover_mutation, elite };
inline constexpr EnumNames<Operator, 6> enum_names(Operator) {
  return {{{"initial", Operator::initial},
           {"copy", Operator::copy},
           {"mutation", Operator::mutation},
           {"crossover", Operator::crossover},
           {"crossover+mutation", Operator::crossover_mutation},
           {"elite", Operator::elite}}};
}

// What one simulation of a genome produced. A failed evaluation has survival 0 (DESIGN.md,
// "One bad genome never stops a run").
struct Evaluation {
  double survival = 0.0;
  std::vector<double> descriptor;  // the condition's behaviour descriptor (Nm0, Nm1 or Nm2)
  bool failed = false;
  std::string failure_reason;
  double seconds = 0.0;  // wall-clock time of the simulation
  friend bool operator==(const Evaluation&, const Evaluation&) = default;
};

// The one way a failed evaluation is made: survival 0, flagged with its reason, and a descriptor
// of `descriptor_dimension` zeros, so that novelty can still be scored for its run.
inline Evaluation failed_evaluation(std::string reason, std::size_t descriptor_dimension) {
  Evaluation failed;
  failed.failed = true;
  failed.failure_reason = std::move(reason);
  failed.descriptor.assign(descriptor_dimension, 0.0);
  return failed;
}

struct Individual {
  GenomeId id = kNoGenome;
  Genome genome;
  std::vector<GenomeId> parents;  // none (initial), one (copy, mutation, elite) or two (crossover)
  Operator made_by = Operator::initial;
  // False when `evaluation` was copied from an identical genome: evaluation is a pure function of
  // the genome (SPEC §8), so the genome is not simulated again.
  bool needs_evaluation = true;
  // Whose simulation `evaluation` is: kNoGenome until evaluated, `id` once its own evaluation is
  // recorded, an ancestor's id when reused.
  GenomeId result_source = kNoGenome;
  Evaluation evaluation;
  double novelty = 0.0;  // scored by the generation loop, against the archive and the population
  friend bool operator==(const Individual&, const Individual&) = default;
};

}  // namespace benthic
