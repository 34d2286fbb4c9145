#include "evo/novelty.hpp"

#include "evo/descriptor_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace benthic {
namespace {

// Individuals scored together while the archive is streamed once: 16 Nm2 descriptors (256 kB)
// stay in cache against each archive entry.
constexpr std::size_t kScoringBlock = 16;

// The k smallest squared distances seen so far, in increasing order. Which of several equal
// values is kept cannot matter: the result is the values' multiset.
class NearestSquares {
 public:
  explicit NearestSquares(std::size_t k) : k_(k) { kept_.reserve(k); }
  // A candidate larger than this cannot enter: the bound for squared_distance_within.
  double bound() const {
    if (k_ == 0) return -std::numeric_limits<double>::infinity();  // nothing can enter
    return kept_.size() < k_ ? std::numeric_limits<double>::infinity() : kept_.back();
  }
  void offer(double squared) {
    if (!(squared < bound())) return;  // bound() is -inf when k_ == 0
    if (kept_.size() == k_) kept_.pop_back();
    kept_.insert(std::upper_bound(kept_.begin(), kept_.end(), squared), squared);
  }
  // The mean of the square roots, summed in increasing order (0 with no candidate).
  double mean_root() const {
    if (kept_.empty()) return 0.0;
    double sum = 0.0;
    for (const double squared : kept_) sum += std::sqrt(squared);
    return sum / static_cast<double>(kept_.size());
  }

 private:
  std::size_t k_;
  std::vector<double> kept_;
};

std::size_t common_dimension(const NoveltyArchive& archive,
                             std::span<const std::span<const double>> population) {
  std::size_t dimension =
      archive.empty() ? (population.empty() ? 0 : population[0].size()) : archive.dimension();
  for (std::size_t i = 0; i < population.size(); ++i)
    if (population[i].size() != dimension)
      throw std::invalid_argument("novelty: descriptor " + std::to_string(i) + " has dimension " +
                                  std::to_string(population[i].size()) + ", expected " +
                                  std::to_string(dimension));
  return dimension;
}

}  // namespace

ArchiveEntry NoveltyArchive::entry(std::size_t index) const {
  const GenomeId genome = genomes_.at(index);  // the bounds check, before the block is touched
  const double* row =
      blocks_[index / kArchiveBlockEntries].data() + (index % kArchiveBlockEntries) * dimension_;
  return {std::span<const double>(row, dimension_), genome, generations_[index]};
}

void NoveltyArchive::add(std::span<const double> descriptor, GenomeId genome, int generation) {
  if (empty()) dimension_ = descriptor.size();
  if (descriptor.size() != dimension_)
    throw std::invalid_argument("novelty archive: descriptor of dimension " +
                                std::to_string(descriptor.size()) + " in an archive of dimension " +
                                std::to_string(dimension_));
  if (size() % kArchiveBlockEntries == 0) {
    blocks_.emplace_back();
    blocks_.back().reserve(kArchiveBlockEntries * dimension_);
  }
  blocks_.back().insert(blocks_.back().end(), descriptor.begin(), descriptor.end());
  genomes_.push_back(genome);
  generations_.push_back(generation);
}

std::vector<double> novelty_scores(const NoveltyArchive& archive,
                                   std::span<const std::span<const double>> population, int k,
                                   bool self_neighbour) {
  const std::size_t dimension = common_dimension(archive, population);
  const std::size_t n = population.size(), archived = archive.size();
  const std::size_t kept = static_cast<std::size_t>(std::max(0, k));

  // The population's own distances first, computed once for both members of each pair: they
  // give every member a bound before the archive is streamed.
  std::vector<NearestSquares> nearest(n, NearestSquares(kept));
  for (std::size_t i = 0; i < n; ++i) {
    if (self_neighbour) nearest[i].offer(0.0);
    for (std::size_t j = i + 1; j < n; ++j) {
      const double squared =
          squared_distance(population[i].data(), population[j].data(), dimension);
      nearest[i].offer(squared);
      nearest[j].offer(squared);
    }
  }
  for (std::size_t first = 0; first < n; first += kScoringBlock) {
    const std::size_t last = std::min(n, first + kScoringBlock);
    for (std::size_t a = 0; a < archived; ++a) {
      const double* entry = archive.entry(a).descriptor.data();
      for (std::size_t i = first; i < last; ++i)
        nearest[i].offer(
            squared_distance_within(population[i].data(), entry, dimension, nearest[i].bound()));
    }
  }
  std::vector<double> novelty(n);
  for (std::size_t i = 0; i < n; ++i) novelty[i] = nearest[i].mean_root();
  return novelty;
}

std::size_t archive_novel(NoveltyArchive& archive,
                          std::span<const std::span<const double>> population,
                          std::span<const double> novelty, std::span<const GenomeId> ids,
                          double threshold, int generation) {
  if (novelty.size() != population.size() || ids.size() != population.size())
    throw std::invalid_argument("archive_novel: descriptors, novelty and ids differ in length");
  std::size_t added = 0;
  for (std::size_t i = 0; i < population.size(); ++i)
    if (novelty[i] > threshold) {
      archive.add(population[i], ids[i], generation);
      ++added;
    }
  return added;
}

std::size_t score_novelty(std::vector<Individual>& population, NoveltyArchive& archive,
                          const Condition& condition, const NoveltyParams& params, int generation) {
  if (!condition.uses_novelty()) return 0;
  std::vector<std::span<const double>> descriptors;
  std::vector<GenomeId> ids;
  descriptors.reserve(population.size());
  ids.reserve(population.size());
  for (const Individual& individual : population) {
    descriptors.emplace_back(individual.evaluation.descriptor);
    ids.push_back(individual.id);
  }
  const std::vector<double> novelty =
      novelty_scores(archive, descriptors, params.k, params.self_neighbour);
  for (std::size_t i = 0; i < population.size(); ++i) population[i].novelty = novelty[i];
  return archive_novel(archive, descriptors, novelty, ids, condition.archive_threshold, generation);
}

}  // namespace benthic
