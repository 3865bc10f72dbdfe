#include "fit/btf/randomized_svd.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "fit/btf/blas_gemm.hpp"
#include "spectral/bytes.hpp"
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

// Columns are summed in groups of kGroupBlocks consecutive blocks, each group's sums from zero,
// then the groups' sums in group order: a fixed order however the groups are shared out, so the
// result is the same for any block reader, thread count or rank count (RankShare).
constexpr std::size_t kGroupBlocks = 64;

struct GroupSums {
  std::vector<Eigen::MatrixXd> sums;     // added to the pass's totals in group order
  std::vector<Eigen::MatrixXf> columns;  // per matrix, the group's own columns (the last pass's P)
};

void put_matrix(std::string& out, const auto& m) {
  put(out, static_cast<std::uint64_t>(m.rows())), put(out, static_cast<std::uint64_t>(m.cols()));
  out.append(reinterpret_cast<const char*>(m.data()), static_cast<std::size_t>(m.size()) * sizeof(*m.data()));
}
template <typename Matrix>
Matrix get_matrix(ByteReader& in) {
  const auto rows = static_cast<Eigen::Index>(in.get<std::uint64_t>()), cols = static_cast<Eigen::Index>(in.get<std::uint64_t>());
  const auto values = in.get_all<typename Matrix::Scalar>(static_cast<std::size_t>(rows * cols));
  return Eigen::Map<const Matrix>(values.data(), rows, cols);
}

// One pass over the columns: visit(m, first, count, block of matrix m, group's sums) for each
// block, the matrices of a block on all cores, into its group's sums (shaped as `totals`, zeroed
// per group), which are then added into `totals` in group order; with `columns` (one buffer of
// rows × cols per matrix), each block's visit writes group.columns[m] (rows × the group's
// columns), placed into `columns` afterwards. Block products are single precision (each is a
// sum over one block); sums are double. `blocks` is kept across passes: blocks this large,
// allocated per pass, would be faulted in again each time.
template <typename Visit>
void for_blocks(const ColumnBlocks& a, std::vector<Eigen::MatrixXf>& blocks, std::vector<Eigen::MatrixXd>& totals, std::vector<Eigen::MatrixXf>* columns,
                Visit&& visit) {
  blocks.resize(a.matrices);
  const std::size_t group_cols = kGroupBlocks * a.block, groups = (a.cols + group_cols - 1) / group_cols;
  auto compute = [&](std::size_t g) {
    GroupSums group;
    for (const Eigen::MatrixXd& t : totals) group.sums.push_back(Eigen::MatrixXd::Zero(t.rows(), t.cols()));
    const std::size_t begin = g * group_cols, end = std::min(a.cols, begin + group_cols);
    if (columns)
      for (const Eigen::MatrixXf& c : *columns) group.columns.emplace_back(c.rows(), static_cast<Eigen::Index>(end - begin));
    for (std::size_t first = begin; first < end; first += a.block) {
      const std::size_t count = std::min(a.block, end - first);
      a.read(first, count, blocks);
      for (const Eigen::MatrixXf& b : blocks)
        if (b.rows() != static_cast<Eigen::Index>(a.rows) || b.cols() != static_cast<Eigen::Index>(count))
          throw std::invalid_argument("randomized_svd: a block read has the wrong shape");
      parallel_for(a.matrices, [&](std::size_t mb, std::size_t me) {
        for (std::size_t m = mb; m < me; ++m) visit(m, first, count, blocks[m], group, first - begin);
      });
    }
    return group;
  };
  auto take = [&](std::size_t g, GroupSums group) {
    for (std::size_t i = 0; i < totals.size(); ++i) totals[i] += group.sums[i];
    if (columns)
      for (std::size_t m = 0; m < columns->size(); ++m) (*columns)[m].middleCols(static_cast<Eigen::Index>(g * group_cols), group.columns[m].cols()) = group.columns[m];
  };
  if (a.share.size <= 1) {
    for (std::size_t g = 0; g < groups; ++g) take(g, compute(g));
    return;
  }
  // Shared: rank r sums the groups g with g mod N = r, a round of N groups at a time (memory: N
  // groups' sums), all-gathered and taken in group order.
  auto bytes_of = [&](std::size_t g) {
    const GroupSums group = compute(g);
    std::string bytes;
    for (const Eigen::MatrixXd& m : group.sums) put_matrix(bytes, m);
    for (const Eigen::MatrixXf& m : group.columns) put_matrix(bytes, m);
    return bytes;
  };
  auto take_bytes = [&](std::size_t g, const std::string& bytes) {
    ByteReader in(bytes);
    GroupSums group;
    for (std::size_t i = 0; i < totals.size(); ++i) group.sums.push_back(get_matrix<Eigen::MatrixXd>(in));
    if (columns)
      for (std::size_t m = 0; m < columns->size(); ++m) group.columns.push_back(get_matrix<Eigen::MatrixXf>(in));
    take(g, std::move(group));
  };
  share_items(a.share, groups, bytes_of, take_bytes, 1);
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
  // The totals of a pass: y per matrix (R × L), then (first pass) ‖A‖² per matrix (1 × 1).
  std::vector<Eigen::MatrixXd> totals(M, Eigen::MatrixXd::Zero(R, L));
  for (std::size_t m = 0; m < M; ++m) totals.push_back(Eigen::MatrixXd::Zero(1, 1));
  std::vector<Eigen::MatrixXf> yb(M, Eigen::MatrixXf(R, L)), z(M);
  for_blocks(a, blocks, totals, nullptr, [&](std::size_t m, std::size_t first, std::size_t count, const Eigen::MatrixXf& b, GroupSums& g, std::size_t) {
    gemm(b, false, omega_rows(first, count, l, options.seed).cast<float>(), false, yb[m]);
    g.sums[m] += yb[m].cast<double>();
    g.sums[M + m](0, 0) += b.cast<double>().squaredNorm();
  });
  std::vector<double> norm2(M);
  for (std::size_t m = 0; m < M; ++m) norm2[m] = totals[M + m](0, 0);
  totals.resize(M);
  std::vector<Eigen::MatrixXd> basis(M);
  std::vector<Eigen::MatrixXf> basis_f(M);
  for (int q = 0; q < options.power_iterations; ++q) {
    parallel_for(M, [&](std::size_t begin, std::size_t end) {
      for (std::size_t m = begin; m < end; ++m) basis[m] = orthonormal(totals[m]), basis_f[m] = basis[m].cast<float>(), totals[m].setZero();
    });
    for_blocks(a, blocks, totals, nullptr, [&](std::size_t m, std::size_t, std::size_t, const Eigen::MatrixXf& b, GroupSums& g, std::size_t) {
      gemm(b, true, basis_f[m], false, z[m]);
      gemm(b, false, z[m], false, yb[m]);
      g.sums[m] += yb[m].cast<double>();
    });
  }
  parallel_for(M, [&](std::size_t begin, std::size_t end) {
    for (std::size_t m = begin; m < end; ++m) basis[m] = orthonormal(totals[m]), basis_f[m] = basis[m].cast<float>();
  });
  // P = Qᵀ A (l × cols, kept: it is the size of the result), so one last pass gives both
  // P Pᵀ = W Λ Wᵀ (A's left singular vectors Q W, values √λ) and SxV = Pᵀ W.
  std::vector<Eigen::MatrixXf> p(M, Eigen::MatrixXf(L, static_cast<Eigen::Index>(a.cols)));
  std::vector<Eigen::MatrixXd> gram(M, Eigen::MatrixXd::Zero(L, L));
  for_blocks(a, blocks, gram, &p, [&](std::size_t m, std::size_t, std::size_t count, const Eigen::MatrixXf& b, GroupSums& g, std::size_t at) {
    Eigen::MatrixXf& pb = z[m];
    gemm(basis_f[m], true, b, false, pb);
    g.sums[m].noalias() += pb.cast<double>() * pb.cast<double>().transpose();
    g.columns[m].middleCols(static_cast<Eigen::Index>(at), static_cast<Eigen::Index>(count)) = pb;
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
