#include "engine/grn/network.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/core/cpu_dispatch.hpp"

namespace benthic {

namespace {

// Register tile of the batched product: kRowTile stacked weight rows times kCellTile cells (6 AVX
// or 12 SSE2 accumulators). Of the tiles tried (4-16 rows x 1-8 cells) the fastest, and as fast
// as Eigen's own GEMM on the same product (which would not sum in a fixed order). The cells left
// over (all of them in an organism of one or two cells) go one at a time in blocks of up to
// kColumnRows rows, which need the fewest instructions per cell: each weight is loaded once, into
// its multiplication, and the loop over the regulators runs a quarter as often.
constexpr int kRowTile = 8;
constexpr int kCellTile = 3;
constexpr int kColumnRows = 32;

std::vector<Protein> proteins_in_row_order(const Genome& genome) {
  std::vector<Protein> all(genome.inputs);
  all.insert(all.end(), genome.regulatory.begin(), genome.regulatory.end());
  all.insert(all.end(), genome.outputs.begin(), genome.outputs.end());
  return all;
}

// The affinities u+ and u- of `target` regulated by `regulator` (SPEC §6).
struct Affinity {
  int enhancing;
  int inhibiting;
};
Affinity affinity(const Protein& target, const Protein& regulator, const GrnParams& params) {
  const int p = params.precision;
  if (params.affinity == AffinityRule::paper)
    return {p - std::abs(target.enh - regulator.id), p - std::abs(target.inh - regulator.id)};
  return {p - std::abs(regulator.enh - target.id), p - std::abs(regulator.inh - target.id)};
}

// Four doubles side by side (GCC's vector extension): one AVX register in the x86-64-v3 clone, two
// SSE2 registers in the baseline; element-wise operations, so the same bits either way. Aligned
// as a double, so that it loads and stores any four consecutive doubles.
using Lanes4 = double __attribute__((vector_size(4 * sizeof(double)), aligned(alignof(double))));

// sums[c * stacked_rows + r] = sum over k of weights(r, k) * concentration k of cell c, for the
// kRows rows from row0 and kCells cells whose columns start column_stride apart. Each sum starts at
// 0 and adds k = 0, 1, ... in order, exactly as a plain loop does: the tiling only chooses which
// sums run side by side (element-wise products and sums, no reassociation). Not Eigen's fixed-size
// vectors, whose packet width the preprocessor chooses (SSE2 in both clones), and always inlined,
// so that each clone of step_cells gets its own instruction set.
template <int kCells, int kRows>
[[gnu::always_inline]] inline void accumulate_block(const double* weights, int stacked_rows,
                                                    int row0, int regulators,
                                                    const double* concentrations,
                                                    Eigen::Index column_stride, double* sums) {
  constexpr int kGroups = kRows / 4;
  Lanes4 acc[kCells][kGroups] = {};
  for (int k = 0; k < regulators; ++k) {
    const auto* w = reinterpret_cast<const Lanes4*>(
        weights + static_cast<std::ptrdiff_t>(k) * stacked_rows + row0);
    for (int c = 0; c < kCells; ++c) {
      const double x = concentrations[c * column_stride + k];
      for (int g = 0; g < kGroups; ++g) acc[c][g] += w[g] * x;
    }
  }
  for (int c = 0; c < kCells; ++c)
    for (int g = 0; g < kGroups; ++g)
      reinterpret_cast<Lanes4*>(sums + c * stacked_rows + row0)[g] = acc[c][g];
}

}  // namespace

GrnNetwork::GrnNetwork(const Genome& genome, const GrnParams& params)
    : inputs_(static_cast<int>(genome.inputs.size())),
      regulatory_(static_cast<int>(genome.regulatory.size())),
      initial_concentration_(params.initial_concentration) {
  const int expected_inputs = grn_input_count(params);
  if (inputs_ != expected_inputs)
    throw std::invalid_argument("GRN genome has " + std::to_string(inputs_) + " inputs, expected " +
                                std::to_string(expected_inputs) + " (grn.bias_input)");
  if (genome.outputs.size() != kOutputs)
    throw std::invalid_argument("GRN genome has " + std::to_string(genome.outputs.size()) +
                                " outputs, expected " + std::to_string(kOutputs));
  if (params.bias_input) bias_row_ = static_cast<int>(Input::bias);

  const std::vector<Protein> proteins = proteins_in_row_order(genome);
  const int n = protein_count();
  rate_ = genome.delta / n;

  // u_max over every ordered pair, self-pairs, outputs as regulators and inputs as targets
  // included (SPEC §6), although only regulator -> target pairs get a weight.
  max_enhancing_ = max_inhibiting_ = std::numeric_limits<int>::min();
  for (const Protein& target : proteins)
    for (const Protein& regulator : proteins) {
      const Affinity u = affinity(target, regulator, params);
      max_enhancing_ = std::max(max_enhancing_, u.enhancing);
      max_inhibiting_ = std::max(max_inhibiting_, u.inhibiting);
    }

  const int targets = target_count();
  stacked_rows_ = (2 * targets + kRowTile - 1) / kRowTile * kRowTile;
  weights_.assign(static_cast<std::size_t>(stacked_rows_) * regulator_count(), 0.0);
  for (int k = 0; k < regulator_count(); ++k)
    for (int t = 0; t < targets; ++t) {
      const Affinity u = affinity(proteins[inputs_ + t], proteins[k], params);
      // exp(beta u - u_max) exactly, as the 2016 library computes it (not beta (u - u_max)).
      double* column = weights_.data() + static_cast<std::ptrdiff_t>(k) * stacked_rows_;
      column[t] = std::exp(genome.beta * u.enhancing - max_enhancing_);
      column[targets + t] = std::exp(genome.beta * u.inhibiting - max_inhibiting_);
    }
}

double GrnNetwork::enhancing_weight(int target, int regulator) const {
  return weights_[static_cast<std::size_t>(regulator) * stacked_rows_ + target];
}

double GrnNetwork::inhibiting_weight(int target, int regulator) const {
  return weights_[static_cast<std::size_t>(regulator) * stacked_rows_ + target_count() + target];
}

Eigen::VectorXd GrnNetwork::initial_concentrations() const {
  Eigen::VectorXd c = Eigen::VectorXd::Constant(protein_count(), initial_concentration_);
  if (bias_row_ >= 0) c[bias_row_] = 1.0;
  return c;
}

Eigen::MatrixXd GrnNetwork::initial_concentrations(int cells) const {
  return initial_concentrations().replicate(1, cells);
}

void GrnNetwork::update_targets(double* __restrict concentrations,
                                const double* __restrict enhancing,
                                const double* __restrict inhibiting) const {
  double* targets = concentrations + inputs_;
  const int count = target_count();
  double sum = 0.0;
  for (int t = 0; t < count; ++t) {
    const double c = targets[t] + rate_ * (enhancing[t] - inhibiting[t]);
    targets[t] = c < 0.0 ? 0.0 : c;  // written so that a NaN stays NaN
    sum += targets[t];
  }
  if (sum == 0.0) return;
  for (int t = 0; t < count; ++t) targets[t] /= sum;
}

void GrnNetwork::step_cell(Eigen::Ref<Eigen::VectorXd> concentrations) const {
  const int targets = target_count();
  std::vector<double> enhancing(targets), inhibiting(targets);
  for (int t = 0; t < targets; ++t) {
    double g = 0.0, h = 0.0;
    for (int k = 0; k < regulator_count(); ++k) {
      g += enhancing_weight(t, k) * concentrations[k];
      h += inhibiting_weight(t, k) * concentrations[k];
    }
    enhancing[t] = g;
    inhibiting[t] = h;
  }
  update_targets(concentrations.data(), enhancing.data(), inhibiting.data());
}

BENTHIC_CPU_DISPATCH void GrnNetwork::step_cells(Eigen::Ref<Eigen::MatrixXd> concentrations) const {
  const Eigen::Index cells = concentrations.cols();
  const Eigen::Index stride = concentrations.outerStride();
  const int targets = target_count();
  // Sums of one tile of cells: all g and h are computed before any concentration changes. On the
  // stack for networks of up to kStackRows stacked rows (no allocation per step), else allocated.
  constexpr int kStackRows = 128;
  std::array<double, kCellTile * kStackRows> on_stack;
  std::vector<double> allocated;
  if (stacked_rows_ > kStackRows)
    allocated.resize(static_cast<std::size_t>(kCellTile) * stacked_rows_);
  const std::span<double> sums =
      stacked_rows_ > kStackRows
          ? std::span<double>(allocated)
          : std::span<double>(on_stack.data(), static_cast<std::size_t>(kCellTile) * stacked_rows_);
  auto update_tile = [&](Eigen::Index first, int tile) {
    for (int c = 0; c < tile; ++c) {
      const double* cell_sums = sums.data() + static_cast<std::ptrdiff_t>(c) * stacked_rows_;
      update_targets(concentrations.data() + (first + c) * stride, cell_sums, cell_sums + targets);
    }
  };
  const double* weights = weights_.data();
  const int regulators = regulator_count();
  Eigen::Index first = 0;
  for (; first + kCellTile <= cells; first += kCellTile) {
    for (int row0 = 0; row0 < stacked_rows_; row0 += kRowTile)
      accumulate_block<kCellTile, kRowTile>(weights, stacked_rows_, row0, regulators,
                                            concentrations.data() + first * stride, stride,
                                            sums.data());
    update_tile(first, kCellTile);
  }
  for (; first < cells; ++first) {
    const double* column = concentrations.data() + first * stride;
    int row0 = 0;
    for (; row0 + kColumnRows <= stacked_rows_; row0 += kColumnRows)
      accumulate_block<1, kColumnRows>(weights, stacked_rows_, row0, regulators, column, stride,
                                       sums.data());
    for (; row0 < stacked_rows_; row0 += kRowTile)
      accumulate_block<1, kRowTile>(weights, stacked_rows_, row0, regulators, column, stride,
                                    sums.data());
    update_tile(first, 1);
  }
}

}  // namespace benthic
