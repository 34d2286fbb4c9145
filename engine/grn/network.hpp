// The artificial gene regulatory network of a genome (SPEC.md §6): the enhancing and inhibiting
// weights, computed once per genome and shared by every cell of the organism, and the dynamics
// step applied to one cell or to all cells at once.
//
// A cell's concentrations are one vector of N = inputs + regulatory + outputs values, in rows
//   [0, I)          inputs, in `Input` order          (written by the cell before each step)
//   [I, I + R)      regulatory proteins, genome order
//   [I + R, N)      outputs, in `Output` order          (read by the cell after each step)
// so that the regulators (inputs then regulatory) are the leading K = I + R rows and the targets
// (regulatory then outputs) the trailing T = R + O rows. An organism's concentrations are an
// N x cells column-major matrix: one contiguous column per cell, so that writing a cell's inputs,
// reading its outputs, copying it into a daughter or swap-removing it touches one column. (Cells
// as rows would cost the product the same, vectorised over cells instead of targets, but would
// scatter every per-cell access across N cache lines.)
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/core/world_params.hpp"
#include "engine/grn/genome.hpp"

namespace benthic {

// The number of input proteins of a genome under `params`: 9, or 10 with the bias (SPEC §5.3).
inline int grn_input_count(const GrnParams& params) {
  return params.bias_input ? kMaxInputs : kMaxInputs - 1;
}

class GrnNetwork {
 public:
  // Throws std::invalid_argument when the genome's input or output count does not match `params`.
  GrnNetwork(const Genome& genome, const GrnParams& params);

  int input_count() const { return inputs_; }
  int regulatory_count() const { return regulatory_; }
  int output_count() const { return kOutputs; }
  int protein_count() const { return inputs_ + regulatory_ + kOutputs; }
  int regulator_count() const { return inputs_ + regulatory_; }  // K: rows [0, K)
  int target_count() const { return regulatory_ + kOutputs; }    // T: rows [I, N)

  int input_row(Input input) const { return static_cast<int>(input); }
  int regulatory_row(int index) const { return inputs_ + index; }
  int output_row(Output output) const { return inputs_ + regulatory_ + static_cast<int>(output); }

  // w+ and w- of target `target` (row I + target) regulated by regulator `regulator` (row
  // `regulator`): exp(beta u - u_max).
  double enhancing_weight(int target, int regulator) const;
  double inhibiting_weight(int target, int regulator) const;
  // u+_max and u-_max: the maxima over every ordered pair of the genome's proteins.
  int max_enhancing_affinity() const { return max_enhancing_; }
  int max_inhibiting_affinity() const { return max_inhibiting_; }

  // Every protein at GrnParams::initial_concentration, except the bias input, which is the
  // constant 1 (inputs are overwritten by the cell before each step anyway).
  Eigen::VectorXd initial_concentrations() const;
  Eigen::MatrixXd initial_concentrations(int cells) const;

  // One step of one cell's concentration vector (N values). For every target j:
  //   g_j = sum_k c_k w+_jk,  h_j = sum_k c_k w-_jk   (k over the regulators in row order, each sum
  //                                                    accumulated from 0 in that order)
  //   c_j <- max(0, c_j + (delta / N) (g_j - h_j))    (all g, h from the concentrations before)
  // then the targets are divided by their sum (accumulated in row order) unless it is 0.
  // A NaN propagates (it is not clamped to 0), so that the caller can detect a failed evaluation.
  void step_cell(Eigen::Ref<Eigen::VectorXd> concentrations) const;

  // The same step for every column of an N x cells matrix; each column's result equals
  // step_cell's bit for bit (every sum runs over k in the same order, whatever the tiling).
  // Cost: 2 T K multiply-adds per cell (7.6 M for 1000 cells with 50 regulatory proteins, about
  // 2-4 ms on one SSE2 core; 0.9 M and well under 1 ms with 10), done as a register-tiled product
  // of the stacked weights with a tile of columns, as fast as Eigen's GEMM.
  void step_cells(Eigen::Ref<Eigen::MatrixXd> concentrations) const;

 private:
  // c_j update and normalisation of one cell, from its g (T values) and h (T values), which never
  // overlap its concentrations (restrict: the compiler then tests no overlap at run time).
  void update_targets(double* __restrict concentrations, const double* __restrict enhancing,
                      const double* __restrict inhibiting) const;

  int inputs_ = 0;
  int regulatory_ = 0;
  int bias_row_ = -1;  // row of the bias input, -1 without one
  int max_enhancing_ = 0;
  int max_inhibiting_ = 0;
  double rate_ = 0.0;  // delta / N
  double initial_concentration_ = 0.0;
  // The weights stacked column-major: column k holds regulator k's weights on every target, w+ in
  // rows [0, T), w- in rows [T, 2T), zeros up to stacked_rows_ (a multiple of the row tile).
  int stacked_rows_ = 0;
  std::vector<double> weights_;
};

}  // namespace benthic
