// Novelty search (SPEC.md §7, "Novelty"; Lehman & Stanley 2008): an archive of past behaviours
// that is never pruned, and the novelty of a population's members against it.
//
// Cost of scoring a population of P against an archive of A entries of dimension D: at most
// P·(A + P)·D multiply-adds for the distances (about 4·10⁹ for P = 200, A = 10⁴ and Nm2's
// D = 2000: a few seconds on one core). Each member keeps its k nearest so far, and a distance
// to an archive entry stops as soon as its partial sum exceeds the k-th of them
// (evo/descriptor_distance.hpp): the same bits as computing every distance in full, at a
// fraction of the cost once the archive holds neighbours near every member. The population is
// scored in blocks so that the archive is streamed from memory once per block rather than once
// per individual. The archive holds A·D doubles (160 MB at A = 10⁴, D = 2000), in blocks of
// kArchiveBlockEntries entries reserved whole: it never holds more than one block of slack and
// never reallocates, so the master's memory is the archive's size (jobs/plan/cost_model.cpp),
// not twice it as a doubling vector would make it.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "evo/condition.hpp"
#include "evo/evo_params.hpp"
#include "evo/individual.hpp"

namespace benthic {

inline constexpr std::size_t kArchiveBlockEntries = 64;

// One archived behaviour; `descriptor` views the archive's storage (valid as long as the archive).
struct ArchiveEntry {
  std::span<const double> descriptor;
  GenomeId genome = kNoGenome;
  int generation = 0;  // the generation whose scoring added it
};

class NoveltyArchive {
 public:
  std::size_t size() const { return genomes_.size(); }
  bool empty() const { return genomes_.empty(); }
  // The descriptors' dimension, set by the first entry (0 while the archive is empty).
  std::size_t dimension() const { return dimension_; }
  ArchiveEntry entry(std::size_t index) const;
  // The doubles of storage the descriptors hold: size() * dimension() and at most one block more.
  std::size_t reserved_values() const { return blocks_.size() * kArchiveBlockEntries * dimension_; }
  // Appends an entry (also how a checkpoint is restored). Throws std::invalid_argument when the
  // descriptor's dimension differs from the archive's.
  void add(std::span<const double> descriptor, GenomeId genome, int generation);

 private:
  std::size_t dimension_ = 0;
  // Entry i is row i % kArchiveBlockEntries of block i / kArchiveBlockEntries, `dimension_`
  // values each.
  std::vector<std::vector<double>> blocks_;
  std::vector<GenomeId> genomes_;
  std::vector<int> generations_;
};

// The novelty of each member of `population`: the mean Euclidean distance to its k nearest
// neighbours among the archive's entries and the population's members, the member itself
// counting as a neighbour at distance 0 only when `self_neighbour`. With fewer than k candidates
// the mean is over all of them (0 when there is none). Which of several equidistant neighbours
// is taken cannot change the result, and the k distances are summed in increasing order, so the
// result is bit-reproducible. Every descriptor must have the archive's dimension (any common
// dimension when the archive is empty); std::invalid_argument otherwise.
std::vector<double> novelty_scores(const NoveltyArchive& archive,
                                   std::span<const std::span<const double>> population, int k,
                                   bool self_neighbour);

// Adds, in population order, every member whose novelty exceeds `threshold` (strictly), with its
// id and `generation`. Returns the number added.
std::size_t archive_novel(NoveltyArchive& archive,
                          std::span<const std::span<const double>> population,
                          std::span<const double> novelty, std::span<const GenomeId> ids,
                          double threshold, int generation);

// The novelty phase of a generation step, between evaluation and breeding: scores every
// individual's `novelty` from its evaluation's descriptor, then adds the novel ones to the archive
// (scoring always precedes insertion). Does nothing for a condition without novelty. Returns the
// number of entries added.
std::size_t score_novelty(std::vector<Individual>& population, NoveltyArchive& archive,
                          const Condition& condition, const NoveltyParams& params, int generation);

}  // namespace benthic
