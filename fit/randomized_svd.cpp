#include "fit/randomized_svd.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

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

template <typename Visit>
void for_blocks(const ColumnBlocks& a, Visit&& visit) {
  Eigen::MatrixXf block;
  for (std::size_t first = 0; first < a.cols; first += a.block) {
    const std::size_t count = std::min(a.block, a.cols - first);
    block.resize(static_cast<Eigen::Index>(a.rows), static_cast<Eigen::Index>(count));
    a.read(first, count, block);
    visit(first, count, block.cast<double>().eval());
  }
}

Eigen::MatrixXd orthonormal(const Eigen::MatrixXd& y) {
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(y);
  return qr.householderQ() * Eigen::MatrixXd::Identity(y.rows(), y.cols());
}

}  // namespace

TruncatedSvd randomized_svd(const ColumnBlocks& a, std::size_t k, const RandomizedSvdOptions& options) {
  if (a.rows == 0 || a.cols == 0 || k == 0 || a.block == 0) throw std::invalid_argument("randomized_svd: empty matrix, block or rank");
  k = std::min({k, a.rows, a.cols});
  const auto extra = std::max(options.oversampling, static_cast<std::size_t>(std::ceil(options.oversampling_ratio * static_cast<double>(k))));
  const std::size_t l = std::min({k + extra, a.rows, a.cols});
  const auto R = static_cast<Eigen::Index>(a.rows);
  // Y = A Ω, then (A Aᵀ)^q Y, orthonormalised between steps.
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(R, static_cast<Eigen::Index>(l));
  double norm2 = 0;
  for_blocks(a, [&](std::size_t first, std::size_t count, const Eigen::MatrixXd& b) {
    y.noalias() += b * omega_rows(first, count, l, options.seed);
    norm2 += b.squaredNorm();
  });
  for (int q = 0; q < options.power_iterations; ++q) {
    const Eigen::MatrixXd basis = orthonormal(y);
    y.setZero();
    for_blocks(a, [&](std::size_t, std::size_t, const Eigen::MatrixXd& b) { y.noalias() += b * (b.transpose() * basis); });
  }
  const Eigen::MatrixXd basis = orthonormal(y);
  // B = Qᵀ A; B Bᵀ = W Λ Wᵀ gives A's left singular vectors Q W and values √λ.
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(l), static_cast<Eigen::Index>(l));
  for_blocks(a, [&](std::size_t, std::size_t, const Eigen::MatrixXd& b) {
    const Eigen::MatrixXd p = basis.transpose() * b;
    gram.noalias() += p * p.transpose();
  });
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  const auto K = static_cast<Eigen::Index>(k);
  Eigen::MatrixXd w(static_cast<Eigen::Index>(l), K);
  TruncatedSvd out;
  out.S.resize(K);
  for (Eigen::Index j = 0; j < K; ++j) {  // eigenvalues ascend: take them from the top
    const Eigen::Index src = static_cast<Eigen::Index>(l) - 1 - j;
    w.col(j) = eig.eigenvectors().col(src);
    out.S(j) = static_cast<float>(std::sqrt(std::max(eig.eigenvalues()(src), 0.0)));
  }
  const Eigen::MatrixXd u = basis * w;
  out.U = u.cast<float>();
  // SxV = Aᵀ U (= V S), and the error from what the projection keeps: ‖A − U Uᵀ A‖² = ‖A‖² − ‖Uᵀ A‖².
  out.SxV.resize(static_cast<Eigen::Index>(a.cols), K);
  double kept = 0;
  for_blocks(a, [&](std::size_t first, std::size_t count, const Eigen::MatrixXd& b) {
    const Eigen::MatrixXd sxv = b.transpose() * u;
    kept += sxv.squaredNorm();
    out.SxV.middleRows(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(count)) = sxv.cast<float>();
  });
  out.rel_error = norm2 > 0 ? std::sqrt(std::max(0.0, 1 - kept / norm2)) : 0.0;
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
  const double total = svd.singularValues().squaredNorm(), kept = svd.singularValues().head(K).squaredNorm();
  out.rel_error = total > 0 ? std::sqrt(std::max(0.0, 1 - kept / total)) : 0.0;
  return out;
}

}  // namespace spax
