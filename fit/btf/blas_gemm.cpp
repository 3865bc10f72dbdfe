#include "fit/btf/blas_gemm.hpp"

#include <mutex>
#include <stdexcept>

#include <cblas.h>

namespace spax {

void gemm(const Eigen::MatrixXf& a, bool transpose_a, const Eigen::MatrixXf& b, bool transpose_b, Eigen::MatrixXf& c, float beta) {
  // OpenBLAS's own threads would compete with the callers' (one product per core at a time).
  static std::once_flag single_threaded;
  std::call_once(single_threaded, [] { openblas_set_num_threads(1); });
  const Eigen::Index m = transpose_a ? a.cols() : a.rows(), k = transpose_a ? a.rows() : a.cols();
  const Eigen::Index kb = transpose_b ? b.cols() : b.rows(), n = transpose_b ? b.rows() : b.cols();
  if (k != kb) throw std::invalid_argument("gemm: inner dimensions differ");
  if (beta == 0.0f) c.resize(m, n);
  else if (c.rows() != m || c.cols() != n) throw std::invalid_argument("gemm: the accumulated product has the wrong shape");
  if (m == 0 || n == 0) return;
  if (k == 0) {  // an empty sum: c keeps beta · c (0 when c was just resized)
    if (beta == 0.0f) c.setZero();
    else c *= beta;
    return;
  }
  cblas_sgemm(CblasColMajor, transpose_a ? CblasTrans : CblasNoTrans, transpose_b ? CblasTrans : CblasNoTrans, static_cast<blasint>(m), static_cast<blasint>(n),
              static_cast<blasint>(k), 1.0f, a.data(), static_cast<blasint>(a.rows()), b.data(), static_cast<blasint>(b.rows()), beta, c.data(),
              static_cast<blasint>(c.rows()));
}

}  // namespace spax
