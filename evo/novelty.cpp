#include "evo/novelty.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace benthic {
namespace {

// Individuals scored together while the archive is streamed once: 16 Nm2 descriptors (256 kB)
// stay in cache against each archive entry.
constexpr std::size_t kScoringBlock = 16;

// Four independent sums in a fixed order: faster than one chain, and the same bits everywhere.
double squared_distance(const double* a, const double* b, std::size_t n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const double d0 = a[i] - b[i], d1 = a[i + 1] - b[i + 1], d2 = a[i + 2] - b[i + 2],
                 d3 = a[i + 3] - b[i + 3];
    s0 += d0 * d0;
    s1 += d1 * d1;
    s2 += d2 * d2;
    s3 += d3 * d3;
  }
  for (; i < n; ++i) {
    const double d = a[i] - b[i];
    s0 += d * d;
  }
  return (s0 + s1) + (s2 + s3);
}

// Mean of the square roots of the k smallest of `squared` (reordered in place). The square root is
// monotonic, so the k smallest squared distances give the k nearest neighbours.
double mean_of_k_smallest_roots(std::span<double> squared, int k) {
  const std::size_t count = std::min(squared.size(), static_cast<std::size_t>(std::max(0, k)));
  if (count == 0) return 0.0;
  std::nth_element(squared.begin(), squared.begin() + static_cast<std::ptrdiff_t>(count - 1),
                   squared.end());
  std::sort(squared.begin(), squared.begin() + static_cast<std::ptrdiff_t>(count));
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) sum += std::sqrt(squared[i]);
  return sum / static_cast<double>(count);
}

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
  return {std::span<const double>(descriptors_.data() + index * dimension_, dimension_),
          genomes_.at(index), generations_.at(index)};
}

void NoveltyArchive::add(std::span<const double> descriptor, GenomeId genome, int generation) {
  if (empty()) dimension_ = descriptor.size();
  if (descriptor.size() != dimension_)
    throw std::invalid_argument("novelty archive: descriptor of dimension " +
                                std::to_string(descriptor.size()) + " in an archive of dimension " +
                                std::to_string(dimension_));
  descriptors_.insert(descriptors_.end(), descriptor.begin(), descriptor.end());
  genomes_.push_back(genome);
  generations_.push_back(generation);
}

std::vector<double> novelty_scores(const NoveltyArchive& archive,
                                   std::span<const std::span<const double>> population, int k,
                                   bool self_neighbour) {
  const std::size_t dimension = common_dimension(archive, population);
  const std::size_t n = population.size(), archived = archive.size(), row = archived + n;

  // The population's own distances, computed once for both members of each pair.
  std::vector<double> among(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      among[i * n + j] = among[j * n + i] =
          squared_distance(population[i].data(), population[j].data(), dimension);

  std::vector<double> novelty(n, 0.0);
  std::vector<double> rows(kScoringBlock * row);
  for (std::size_t first = 0; first < n; first += kScoringBlock) {
    const std::size_t last = std::min(n, first + kScoringBlock);
    for (std::size_t a = 0; a < archived; ++a) {
      const double* entry = archive.entry(a).descriptor.data();
      for (std::size_t i = first; i < last; ++i)
        rows[(i - first) * row + a] = squared_distance(population[i].data(), entry, dimension);
    }
    for (std::size_t i = first; i < last; ++i) {
      double* r = rows.data() + (i - first) * row;
      std::copy_n(among.data() + i * n, n, r + archived);
      std::size_t candidates = row;
      if (!self_neighbour) std::swap(r[archived + i], r[--candidates]);  // drop itself
      novelty[i] = mean_of_k_smallest_roots(std::span<double>(r, candidates), k);
    }
  }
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
