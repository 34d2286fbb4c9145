#include "engine/world/morphogens.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace benthic {
namespace {

constexpr double kMaxBinIndex = 0x1.0p20;
constexpr int kBinIndexBits = 21;

bool emits(const MorphogenLevels& e) {
  return e[0] != 0.0 || e[1] != 0.0 || e[2] != 0.0;
}

// A cube index along one axis, offset to be non-negative and clamped (NaN goes to the low end).
std::uint64_t bin_index(double coordinate, double bin_size) {
  double index = std::floor(coordinate / bin_size);
  if (!(index >= -kMaxBinIndex)) index = -kMaxBinIndex;
  if (!(index <= kMaxBinIndex - 1.0)) index = kMaxBinIndex - 1.0;
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(index) +
                                    static_cast<std::int64_t>(kMaxBinIndex));
}

inline double squared_distance(double x, double y, double z, const Vec3& p) {
  const double dx = x - p.x(), dy = y - p.y(), dz = z - p.z();
  return dx * dx + dy * dy + dz * dz;
}

// Partial sums: emitter i adds to lane i mod 4, held as two SSE2-sized GCC/Clang vectors (lanes
// 0-1 and 2-3); any target computes each lane with the same IEEE operations.
using LanePair = double __attribute__((vector_size(2 * sizeof(double))));
struct Lanes {
  LanePair low{}, high{};
  double combined() const { return (low[0] + low[1]) + (high[0] + high[1]); }
  void add(std::size_t lane, double v) { (lane < 2 ? low : high)[lane % 2] += v; }
};
constexpr std::size_t kLaneCount = 4;

inline LanePair load_pair(const double* from) {
  LanePair v;
  std::memcpy(&v, from, sizeof v);
  return v;
}

// The gradient's six sample points: +x, -x, +y, -y, +z, -z.
std::array<Vec3, 6> gradient_samples(const Vec3& point, double step) {
  std::array<Vec3, 6> samples;
  for (int axis = 0; axis < 3; ++axis) {
    samples[2 * axis] = samples[2 * axis + 1] = point;
    samples[2 * axis][axis] += step;
    samples[2 * axis + 1][axis] -= step;
  }
  return samples;
}

MorphogenGradients gradients_from_samples(const std::array<MorphogenLevels, 6>& levels) {
  MorphogenGradients gradients;
  for (int m = 0; m < kMorphogens; ++m) {
    Vec3 g;
    for (int axis = 0; axis < 3; ++axis) g[axis] = levels[2 * axis][m] - levels[2 * axis + 1][m];
    const double norm = g.norm();
    gradients[m] = norm > 0.0 ? Vec3(g / norm) : Vec3::Zero();
  }
  return gradients;
}

}  // namespace

void MorphogenEmitters::clear() {
  x.clear(), y.clear(), z.clear();
  for (auto& e : emission) e.clear();
}

void MorphogenEmitters::push(const Vec3& position, const MorphogenLevels& e) {
  x.push_back(position.x()), y.push_back(position.y()), z.push_back(position.z());
  for (int m = 0; m < kMorphogens; ++m) emission[m].push_back(e[m]);
}

void build_exact_emitters(std::span<const Vec3> positions,
                          std::span<const MorphogenLevels> emissions, MorphogenEmitters& out) {
  out.clear();
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (emits(emissions[i])) out.push(positions[i], emissions[i]);
}

void build_binned_emitters(double bin_size, std::span<const Vec3> positions,
                           std::span<const MorphogenLevels> emissions, MorphogenEmitters& out,
                           std::vector<std::pair<std::uint64_t, std::uint32_t>>& keys) {
  if (positions.size() == 1) {
    // One cell, one cube: the loop below without its keys and sort, the same operations.
    out.clear();
    const Vec3 centre = Vec3::Zero() + positions[0];
    MorphogenLevels total{};
    for (int m = 0; m < kMorphogens; ++m) total[m] += emissions[0][m];
    MorphogenLevels mean;
    for (int m = 0; m < kMorphogens; ++m) mean[m] = total[m] / 1.0;
    if (emits(mean)) out.push(centre / 1.0, mean);
    return;
  }
  keys.clear();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    const std::uint64_t key = bin_index(p.x(), bin_size) << (2 * kBinIndexBits) |
                              bin_index(p.y(), bin_size) << kBinIndexBits |
                              bin_index(p.z(), bin_size);
    keys.emplace_back(key, static_cast<std::uint32_t>(i));
  }
  // By cube, then by creation order within a cube: sums below run in creation order.
  std::sort(keys.begin(), keys.end());
  out.clear();
  for (std::size_t first = 0; first < keys.size();) {
    std::size_t last = first;
    Vec3 centre = Vec3::Zero();
    MorphogenLevels total{};
    for (; last < keys.size() && keys[last].first == keys[first].first; ++last) {
      const std::uint32_t cell = keys[last].second;
      centre += positions[cell];
      for (int m = 0; m < kMorphogens; ++m) total[m] += emissions[cell][m];
    }
    const auto count = static_cast<double>(last - first);
    MorphogenLevels mean;
    for (int m = 0; m < kMorphogens; ++m) mean[m] = total[m] / count;
    if (emits(mean)) out.push(centre / count, mean);
    first = last;
  }
}

MorphogenField::MorphogenField(const MorphogenParams& params)
    : gradient_step_(params.gradient_step), sources_(params.sources), bin_size_(params.bin_size) {
  if (params.spreading.size() != kMorphogens)
    throw std::invalid_argument("morphogen.spreading needs " + std::to_string(kMorphogens) +
                                " values, not " + std::to_string(params.spreading.size()));
  for (int m = 0; m < kMorphogens; ++m) inverse_spreading_[m] = 1.0 / params.spreading[m];
}

void MorphogenField::rebuild(std::span<const Vec3> positions,
                             std::span<const MorphogenLevels> emissions) {
  if (sources_ == MorphogenSources::binned)
    build_binned_emitters(bin_size_, positions, emissions, emitters_, bin_keys_);
  else
    build_exact_emitters(positions, emissions, emitters_);
}

template <int kPoints>
void MorphogenField::sum(const std::array<Vec3, kPoints>& points,
                         std::array<MorphogenLevels, kPoints>& out) const {
  const double* x = emitters_.x.data();
  const double* y = emitters_.y.data();
  const double* z = emitters_.z.data();
  const double* e0 = emitters_.emission[0].data();
  const double* e1 = emitters_.emission[1].data();
  const double* e2 = emitters_.emission[2].data();
  const std::size_t end = emitters_.size();
  const double a0 = inverse_spreading_[0], a1 = inverse_spreading_[1], a2 = inverse_spreading_[2];
  // Four partial sums (see Lanes), combined pairwise at the end: the order of the additions is
  // fixed by the emitter indices alone.
  for (int k = 0; k < kPoints; ++k) {
    const Vec3& p = points[static_cast<std::size_t>(k)];
    Lanes sum0, sum1, sum2;
    const auto add_pair = [&](std::size_t j, LanePair& s0, LanePair& s1, LanePair& s2) {
      const LanePair dx = load_pair(x + j) - p.x();
      const LanePair dy = load_pair(y + j) - p.y();
      const LanePair dz = load_pair(z + j) - p.z();
      const LanePair d2 = dx * dx + dy * dy + dz * dz;
      s0 += load_pair(e0 + j) / (d2 * a0 + 1.0);
      s1 += load_pair(e1 + j) / (d2 * a1 + 1.0);
      s2 += load_pair(e2 + j) / (d2 * a2 + 1.0);
    };
    std::size_t i = 0;
    for (; i + kLaneCount <= end; i += kLaneCount) {
      add_pair(i, sum0.low, sum1.low, sum2.low);
      add_pair(i + 2, sum0.high, sum1.high, sum2.high);
    }
    for (std::size_t lane = 0; i < end; ++i, ++lane) {
      const double d2 = squared_distance(x[i], y[i], z[i], p);
      sum0.add(lane, e0[i] / (d2 * a0 + 1.0));
      sum1.add(lane, e1[i] / (d2 * a1 + 1.0));
      sum2.add(lane, e2[i] / (d2 * a2 + 1.0));
    }
    out[static_cast<std::size_t>(k)] = {sum0.combined(), sum1.combined(), sum2.combined()};
  }
}

MorphogenLevels MorphogenField::intensity(const Vec3& point) const {
  std::array<MorphogenLevels, 1> levels;
  sum<1>({point}, levels);
  return levels[0];
}

MorphogenGradients MorphogenField::gradients(const Vec3& point) const {
  std::array<MorphogenLevels, 6> levels;
  sum<6>(gradient_samples(point, gradient_step_), levels);
  return gradients_from_samples(levels);
}

void MorphogenField::refresh(std::span<const Vec3> positions, std::span<const std::size_t> cells,
                             std::span<MorphogenLevels> sensed) const {
  for (std::size_t c : cells) sensed[c] = intensity(positions[c]);
}

void MorphogenField::refresh(std::span<const Vec3> positions, std::span<const std::size_t> cells,
                             std::span<MorphogenLevels> sensed,
                             std::span<MorphogenGradients> gradients) const {
  for (std::size_t c : cells) {
    sensed[c] = intensity(positions[c]);
    gradients[c] = this->gradients(positions[c]);
  }
}

}  // namespace benthic
