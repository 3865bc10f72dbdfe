// Truncated SVD of wide matrices A (rows × cols, e.g. directions × texels) that are read in
// blocks of columns and never held whole: the randomized range finder of Halko, Martinsson and
// Tropp (2011) with oversampling and power iterations, in the row space (rows ≪ cols), so
// memory is O(rows × (k + oversampling)) per matrix plus one block and one group's sums.
// Several matrices of the same shape (a BTF's decorrelated channels) are factorised in
// lockstep, so each pass reads the source once for all of them: power_iterations + 2 passes in
// all. The result is what DFMF stores: A ≈ U · SxVᵀ, U orthonormal (rows × k), SxV = V·S
// (cols × k).
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "fit/share/rank_share.hpp"

namespace spax {

struct ColumnBlocks {
  std::size_t rows = 0, cols = 0, block = 4096;  // block: columns per read
  std::size_t matrices = 1;                      // factorised in lockstep
  // Fills out[m] (rows × count) of every matrix m with columns first … first + count − 1
  // (out has `matrices` entries; resize each).
  std::function<void(std::size_t first, std::size_t count, std::vector<Eigen::MatrixXf>& out)> read;
  // Ranks that share the passes: each reads and sums its groups of columns only (64 blocks
  // each), the groups' sums all-gathered and added in group order; every rank gets the result.
  RankShare share;
};

struct TruncatedSvd {
  Eigen::MatrixXf U;    // rows × k, orthonormal columns
  Eigen::VectorXf S;    // k, descending
  Eigen::MatrixXf SxV;  // cols × k
  double rel_error = 0;  // ‖A − U SxVᵀ‖_F / ‖A‖_F
  // The error with the first j + 1 components, j < k (from the kept energy; the last is rel_error).
  std::vector<double> error_by_rank;
};

struct RandomizedSvdOptions {
  // Extra columns of the sketch: max(oversampling, k · oversampling_ratio). Where the spectrum
  // flattens (noise), a sketch of 2k with 3 power iterations stays within 1 % of the exact error.
  std::size_t oversampling = 10;
  double oversampling_ratio = 1.0;
  int power_iterations = 3;
  std::uint64_t seed = 1;  // the same seed, the same result (to float rounding) for any block size
};

// One result per matrix.
std::vector<TruncatedSvd> randomized_svd(const ColumnBlocks& a, std::size_t k, const RandomizedSvdOptions& options = {});

// The exact truncated SVD (Eigen's BDCSVD) of a matrix held in memory: the baseline.
TruncatedSvd exact_svd(const Eigen::MatrixXf& a, std::size_t k);

}  // namespace spax
