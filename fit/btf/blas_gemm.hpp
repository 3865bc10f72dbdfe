// Single-precision matrix products through OpenBLAS, whose kernels are chosen at run time for
// the CPU (AVX2, AVX-512): Eigen, compiled for baseline x86-64, runs them 4-wide. Used by the
// streamed SVD, where these products are most of a BTF's compression time.
#pragma once
#include <Eigen/Core>

namespace spax {

// c = op(a) · op(b) + beta · c, op = transpose where asked; c is resized when beta is 0. Runs on
// the calling thread only: callers already split their work over the cores.
void gemm(const Eigen::MatrixXf& a, bool transpose_a, const Eigen::MatrixXf& b, bool transpose_b, Eigen::MatrixXf& c, float beta = 0.0f);

}  // namespace spax
