#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/QR>

#include "fit/randomized_svd.hpp"

using namespace spax;

namespace {

// rows × cols with singular values 0.8^j (a BTF-like decay) plus 1e-3 noise.
Eigen::MatrixXf decaying(std::size_t rows, std::size_t cols) {
  std::mt19937 rng(7);
  std::normal_distribution<float> g;
  Eigen::MatrixXf u(rows, rows), v(cols, rows);
  for (Eigen::Index i = 0; i < u.size(); ++i) u.data()[i] = g(rng);
  for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = g(rng);
  const Eigen::HouseholderQR<Eigen::MatrixXf> qu(u), qv(v);
  const Eigen::MatrixXf U = qu.householderQ() * Eigen::MatrixXf::Identity(rows, rows), V = qv.householderQ() * Eigen::MatrixXf::Identity(cols, rows);
  Eigen::VectorXf s(rows);
  for (Eigen::Index j = 0; j < s.size(); ++j) s(j) = std::pow(0.8f, static_cast<float>(j));
  Eigen::MatrixXf a = U * s.asDiagonal() * V.transpose();
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] += 1e-3f * g(rng);
  return a;
}

ColumnBlocks blocks_of(const Eigen::MatrixXf& a, std::size_t block) {
  ColumnBlocks b;
  b.rows = static_cast<std::size_t>(a.rows()), b.cols = static_cast<std::size_t>(a.cols()), b.block = block;
  b.read = [&a](std::size_t first, std::size_t count, Eigen::MatrixXf& out) {
    out = a.middleCols(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(count));
  };
  return b;
}

}  // namespace

TEST_CASE("randomized SVD streamed in column blocks: within 1 % of the exact SVD's error at every rank, the same for any block size") {
  const Eigen::MatrixXf a = decaying(120, 2500);
  std::printf("rank   exact error   randomized error\n");
  for (std::size_t k : {1, 2, 4, 8, 16, 32, 64}) {
    const TruncatedSvd exact = exact_svd(a, k), fast = randomized_svd(blocks_of(a, 333), k);
    std::printf("%4zu   %11.6f   %16.6f\n", k, exact.rel_error, fast.rel_error);
    CHECK(fast.rel_error <= exact.rel_error * 1.01 + 1e-6);
    CHECK(fast.rel_error >= exact.rel_error * (1 - 1e-6) - 1e-7);  // no truncation beats the exact one
    // The reported error is the reconstruction's.
    const double direct = (a.cast<double>() - (fast.U * fast.SxV.transpose()).cast<double>()).norm() / a.cast<double>().norm();
    CHECK(fast.rel_error == Approx(direct).epsilon(1e-3).margin(1e-5));
    CHECK((fast.U.transpose() * fast.U - Eigen::MatrixXf::Identity(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff() < 1e-4f);
    CHECK(fast.S(0) == Approx(exact.S(0)).epsilon(1e-4));
  }
  const TruncatedSvd one = randomized_svd(blocks_of(a, 100), 8), other = randomized_svd(blocks_of(a, 2500), 8);
  CHECK(one.rel_error == Approx(other.rel_error).epsilon(1e-9));
  CHECK((one.U * one.SxV.transpose() - other.U * other.SxV.transpose()).cwiseAbs().maxCoeff() < 1e-5f);
}
