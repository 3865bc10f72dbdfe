#include "fit/randomized_svd.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "fit/blas_gemm.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

// Ω's rows for columns first … first + count − 1: each column's Gaussian row from its own
// seed, so Ω does not depend on the block size.
Eigen::MatrixXd omega_rows(std::size_t first, std::size_t count, std::size_t l, std::uint64_t seed) {
  Eigen::MatrixXd o(count, l);
  for (std::size_t c = 0; c < count; ++c) {
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + first + c);
    std::normal_distribution<double> g;
    for (std::size_t j = 0; j < l; ++j) o(c, j) = g(rng);
  }
  return o;
}

// One pass over the columns: visit(m, first, count, block of matrix m), the matrices of a block
// on all cores. Block products are single precision (each is a sum over one block); they are
// accumulated across blocks, orthonormalised and decomposed in double. `blocks` is kept across
// passes: blocks this large, allocated per pass, would be faulted in again each time.
template <typename Visit>
void for_blocks(const ColumnBlocks& a, std::vector<Eigen::MatrixXf>& blocks, Visit&& visit) {
  blocks.resize(a.matrices);
  for (std::size_t first = 0; first < a.cols; first += a.block) {
    const std::size_t count = std::min(a.block, a.cols - first);
    a.read(first, count, blocks);
    for (const Eigen::MatrixXf& b : blocks)
      if (b.rows() != static_cast<Eigen::Index>(a.rows) || b.cols() != static_cast<Eigen::Index>(count))
        throw std::invalid_argument("randomized_svd: a block read has the wrong shape");
    parallel_for(a.matrices, [&](std::size_t begin, std::size_t end) {
      for (std::size_t m = begin; m < end; ++m) visit(m, first, count, blocks[m]);
    });
  }
}

Eigen::MatrixXd orthonormal(const Eigen::MatrixXd& y) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(y);
  return qr.householderQ() * Eigen::MatrixXd::Identity(y.rows(), y.cols());
}

}  // namespace

std::vector<TruncatedSvd> randomized_svd(const ColumnBlocks& a, std::size_t k, const RandomizedSvdOptions& options) {
  if (a.rows == 0 || a.cols == 0 || k == 0 || a.block == 0 || a.matrices == 0) throw std::invalid_argument("randomized_svd: empty matrix, block or rank");
  k = std::min({k, a.rows, a.cols});
  const auto extra = std::max(options.oversampling, static_cast<std::size_t>(std::ceil(options.oversampling_ratio * static_cast<double>(k))));
  const std::size_t l = std::min({k + extra, a.rows, a.cols}), M = a.matrices;
  const auto R = static_cast<Eigen::Index>(a.rows), L = static_cast<Eigen::Index>(l);
  // Y = A Ω, then (A Aᵀ)^q Y, orthonormalised between steps.
  // A block's product goes through its matrix's float buffer `yb`: a temporary of this size per
  // block would be mapped and faulted in each time.
  std::vector<Eigen::MatrixXf> blocks;
  std::vector<Eigen::MatrixXd> y(M, Eigen::MatrixXd::Zero(R, L));
  std::vector<Eigen::MatrixXf> yb(M, Eigen::MatrixXf(R, L)), z(M);
  std::vector<double> norm2(M, 0.0);
  for_blocks(a, blocks, [&](std::size_t m, std::size_t first, std::size_t count, const Eigen::MatrixXf& b) {
    gemm(b, false, omega_rows(first, count, l, options.seed).cast<float>(), false, yb[m]);
    y[m] += yb[m].cast<double>();
    norm2[m] += b.cast<double>().squaredNorm();
  });
  std::vector<Eigen::MatrixXd> basis(M);
  std::vector<Eigen::MatrixXf> basis_f(M);
  for (int q = 0; q < options.power_iterations; ++q) {
    parallel_for(M, [&](std::size_t begin, std::size_t end) {
      for (std::size_t m = begin; m < end; ++m) basis[m] = orthonormal(y[m]), basis_f[m] = basis[m].cast<float>(), y[m].setZero();
    });
    for_blocks(a, blocks, [&](std::size_t m, std::size_t, std::size_t, const Eigen::MatrixXf& b) {
      gemm(b, true, basis_f[m], false, z[m]);
      gemm(b, false, z[m], false, yb[m]);
      y[m] += yb[m].cast<double>();
    });
  }
  parallel_for(M, [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) basis[m] = orthonormal(y[m]), basis_f[m] = basis[m].cast<float>();
  });
  // P = Qᵀ A (l × cols, kept: it is the size of the result), so one last pass gives both
  // P Pᵀ = W Λ Wᵀ (A's left singular vectors Q W, values √λ) and SxV = Pᵀ W.
  std::vector<Eigen::MatrixXf> p(M, Eigen::MatrixXf(L, static_cast<Eigen::Index>(a.cols)));
  std::vector<Eigen::MatrixXd> gram(M, Eigen::MatrixXd::Zero(L, L));
  for_blocks(a, blocks, [&](std::size_t m, std::size_t first, std::size_t count, const Eigen::MatrixXf& b) {
    Eigen::MatrixXf& pb = z[m];
    gemm(basis_f[m], true, b, false, pb);
    gram[m].noalias() += pb.cast<double>() * pb.cast<double>().transpose();
    p[m].middleCols(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(count)) = pb;
  });
  std::vector<TruncatedSvd> out(M);
  const auto K = static_cast<Eigen::Index>(k);
  for (std::size_t m = 0; m < M; ++m) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram[m]);
    Eigen::MatrixXd w(L, K);
    TruncatedSvd& o = out[m];
    o.S.resize(K);
    double kept = 0;
    for (Eigen::Index j = 0; j < K; ++j) {  // eigenvalues ascend: take them from the top
      const Eigen::Index src = L - 1 - j;
      w.col(j) = eig.eigenvectors().col(src);
      const double lambda = std::max(eig.eigenvalues()(src), 0.0);
      o.S(j) = static_cast<float>(std::sqrt(lambda));
      // ‖A − U Uᵀ A‖² = ‖A‖² − Σ λ_j over the kept components.
      kept += lambda;
      o.error_by_rank.push_back(norm2[m] > 0 ? std::sqrt(std::max(0.0, 1 - kept / norm2[m])) : 0.0);
    }
    o.U = (basis[m] * w).cast<float>();
    o.SxV = (p[m].transpose().cast<double>() * w).cast<float>();
    o.rel_error = o.error_by_rank.back();
  }
  return out;
}

TruncatedSvd exact_svd(const Eigen::MatrixXf& a, std::size_t k) {
  const Eigen::MatrixXd d = a.cast<double>();
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(d, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto K = static_cast<Eigen::Index>(std::min<std::size_t>(k, static_cast<std::size_t>(svd.singularValues().size())));
  TruncatedSvd out;
  out.U = svd.matrixU().leftCols(K).cast<float>();
  out.S = svd.singularValues().head(K).cast<float>();
  out.SxV = (svd.matrixV().leftCols(K) * svd.singularValues().head(K).asDiagonal()).cast<float>();
  const double total = svd.singularValues().squaredNorm();
  double kept = 0;
  for (Eigen::Index j = 0; j < K; ++j) {
    kept += svd.singularValues()(j) * svd.singularValues()(j);
    out.error_by_rank.push_back(total > 0 ? std::sqrt(std::max(0.0, 1 - kept / total)) : 0.0);
  }
  out.rel_error = out.error_by_rank.empty() ? 1.0 : out.error_by_rank.back();
  return out;
}

}  // namespace spax
