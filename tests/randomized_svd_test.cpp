#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include <Eigen/QR>

#include "fit/btf/blas_gemm.hpp"
#include "fit/btf/randomized_svd.hpp"
#include "test_support.hpp"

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
  b.read = [&a](std::size_t first, std::size_t count, std::vector<Eigen::MatrixXf>& out) {
    out[0] = a.middleCols(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(count));
  };
  return b;
}

}  // namespace

TEST_CASE("randomized SVD streamed in column blocks: within 1 % of the exact SVD's error at every rank, the same for any block size") {
  const Eigen::MatrixXf a = decaying(120, 2500);
  std::printf("rank   exact error   randomized error\n");
  for (std::size_t k : {1, 2, 4, 8, 16, 32, 64}) {
    const TruncatedSvd exact = exact_svd(a, k), fast = randomized_svd(blocks_of(a, 333), k).front();
    std::printf("%4zu   %11.6f   %16.6f\n", k, exact.rel_error, fast.rel_error);
    CHECK(fast.rel_error <= exact.rel_error * 1.01 + 1e-6);
    CHECK(fast.rel_error >= exact.rel_error * (1 - 1e-6) - 1e-7);  // no truncation beats the exact one
    // The reported error is the reconstruction's.
    const double direct = (a.cast<double>() - (fast.U * fast.SxV.transpose()).cast<double>()).norm() / a.cast<double>().norm();
    CHECK(fast.rel_error == Approx(direct).epsilon(1e-3).margin(1e-5));
    CHECK((fast.U.transpose() * fast.U - Eigen::MatrixXf::Identity(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k))).cwiseAbs().maxCoeff() < 1e-4f);
    CHECK(fast.S(0) == Approx(exact.S(0)).epsilon(1e-4));
  }
  const TruncatedSvd one = randomized_svd(blocks_of(a, 100), 8).front(), other = randomized_svd(blocks_of(a, 2500), 8).front();
  CHECK(one.rel_error == Approx(other.rel_error).epsilon(1e-6));  // block products are single precision
  CHECK((one.U * one.SxV.transpose() - other.U * other.SxV.transpose()).cwiseAbs().maxCoeff() < 1e-5f);
}

TEST_CASE("randomized SVD shared over ranks (threads for MPI ranks): each reads its groups of columns only, and all get one rank's result bit for bit") {
  const Eigen::MatrixXf a = decaying(60, 40000);  // 64-block groups of 100 columns: 7 groups
  const TruncatedSvd alone = randomized_svd(blocks_of(a, 100), 8).front();
  for (std::size_t n : {2, 3, 8}) {
    test::ThreadRanks world(n);
    std::vector<TruncatedSvd> out(n);
    std::vector<std::size_t> columns_read(n, 0);
    std::vector<std::thread> ranks;
    for (std::size_t rank = 0; rank < n; ++rank)
      ranks.emplace_back([&, rank] {
        ColumnBlocks b = blocks_of(a, 100);
        b.share = world.share(rank);
        const auto read = b.read;
        b.read = [&, read, rank](std::size_t first, std::size_t count, std::vector<Eigen::MatrixXf>& m) { columns_read[rank] += count, read(first, count, m); };
        out[rank] = randomized_svd(b, 8).front();
      });
    for (std::thread& t : ranks) t.join();
    INFO(n << " ranks");
    std::size_t total = 0;
    for (std::size_t rank = 0; rank < n; ++rank) {
      CHECK(out[rank].U == alone.U);
      CHECK(out[rank].S == alone.S);
      CHECK(out[rank].SxV == alone.SxV);
      CHECK(out[rank].error_by_rank == alone.error_by_rank);
      total += columns_read[rank];
    }
    CHECK(total == 5 * 40000);  // power iterations (3) + 2 passes, each column read once per pass in all
    if (n == 8) CHECK(columns_read[7] == 0);  // more ranks than groups: the last reads nothing
  }
}

TEST_CASE("randomized SVD of several matrices in lockstep: each as if alone, one read per pass") {
  const Eigen::MatrixXf a = decaying(120, 900), b = 2.0f * decaying(120, 900).cwiseAbs();
  ColumnBlocks both;
  both.rows = 120, both.cols = 900, both.block = 250, both.matrices = 2;
  std::size_t reads = 0;
  both.read = [&](std::size_t first, std::size_t count, std::vector<Eigen::MatrixXf>& out) {
    ++reads;
    out[0] = a.middleCols(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(count));
    out[1] = b.middleCols(static_cast<Eigen::Index>(first), static_cast<Eigen::Index>(count));
  };
  RandomizedSvdOptions o;
  const std::vector<TruncatedSvd> lockstep = randomized_svd(both, 8, o);
  CHECK(reads == 4 * static_cast<std::size_t>(o.power_iterations + 2));  // 4 blocks per pass
  const TruncatedSvd alone_a = randomized_svd(blocks_of(a, 250), 8).front(), alone_b = randomized_svd(blocks_of(b, 250), 8).front();
  CHECK(lockstep[0].rel_error == Approx(alone_a.rel_error).epsilon(1e-6));
  CHECK(lockstep[1].rel_error == Approx(alone_b.rel_error).epsilon(1e-6));
  CHECK(lockstep[1].error_by_rank.size() == 8);
  CHECK(lockstep[1].error_by_rank.back() == lockstep[1].rel_error);
  for (std::size_t j = 1; j < 8; ++j) CHECK(lockstep[1].error_by_rank[j] <= lockstep[1].error_by_rank[j - 1]);
}

TEST_CASE("OpenBLAS products equal Eigen's for every transpose, accumulate with beta, and an empty sum is zero") {
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(37, 19), b = Eigen::MatrixXf::Random(19, 23), bt = b.transpose(), at = a.transpose();
  const Eigen::MatrixXf expected = a * b;
  for (const bool ta : {false, true})
    for (const bool tb : {false, true}) {
      Eigen::MatrixXf c;
      gemm(ta ? at : a, ta, tb ? bt : b, tb, c);
      REQUIRE(c.rows() == 37);
      REQUIRE(c.cols() == 23);
      CHECK((c - expected).cwiseAbs().maxCoeff() < 1e-5f);
    }
  Eigen::MatrixXf c = Eigen::MatrixXf::Ones(37, 23);
  gemm(a, false, b, false, c, 2.0f);
  CHECK((c - (expected + 2 * Eigen::MatrixXf::Ones(37, 23))).cwiseAbs().maxCoeff() < 1e-5f);
  Eigen::MatrixXf wrong(3, 3);
  CHECK_THROWS_AS(gemm(a, false, b, false, wrong, 1.0f), std::invalid_argument);
  CHECK_THROWS_AS(gemm(a, false, a, false, c), std::invalid_argument);
  Eigen::MatrixXf empty;
  gemm(Eigen::MatrixXf(4, 0), false, Eigen::MatrixXf(0, 5), false, empty);
  REQUIRE(empty.rows() == 4);
  CHECK(empty.isZero(0));
}
