#include "fit/btf_hole_fill.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {

BtfHoleFiller::BtfHoleFiller(const ResampledBlock& training, std::size_t reference_band, const HoleFillOptions& options)
    : reference_(reference_band), options_(options) {
  const auto R = static_cast<Eigen::Index>(training.rows), N = static_cast<Eigen::Index>(training.texels);
  const auto K = static_cast<Eigen::Index>(std::max<std::size_t>(1, options.components));
  if (N == 0 || R == 0) throw InputError("BTF hole filling: no texels to learn from");
  Eigen::MatrixXf x(R, N), m(R, N);
  for (Eigen::Index t = 0; t < N; ++t)
    for (Eigen::Index r = 0; r < R; ++r) {
      x(r, t) = training.values[(static_cast<std::size_t>(t) * training.rows + static_cast<std::size_t>(r)) * training.bands + reference_band];
      m(r, t) = training.confidence[static_cast<std::size_t>(t) * training.rows + static_cast<std::size_t>(r)];
    }
  // The confidence-weighted mean ABRDF.
  const Eigen::VectorXf weight = m.rowwise().sum();
  mean_ = (m.cwiseProduct(x).rowwise().sum()).cwiseQuotient(weight.cwiseMax(1e-12f));
  // Weighted NMF, X ≈ W H with W ≥ 0, H ≥ 0: Lee–Seung multiplicative updates with the weights
  // inside, started from the mean ABRDF times a deterministic spread of positive columns.
  Eigen::MatrixXf w(R, K), h(K, N);
  for (Eigen::Index k = 0; k < K; ++k)
    for (Eigen::Index r = 0; r < R; ++r) w(r, k) = mean_(r) * (0.5f + static_cast<float>((r * 7919 + k * 104729) % 1000) / 1000.0f) + 1e-6f;
  const float scale = x.cwiseProduct(m).sum() / std::max(1e-12f, (w * Eigen::MatrixXf::Ones(K, N)).cwiseProduct(m).sum());
  h.setConstant(std::max(scale, 1e-6f));
  const Eigen::MatrixXf mx = m.cwiseProduct(x);
  constexpr float tiny = 1e-12f;
  Eigen::MatrixXf mwh(R, N), num_h(K, N), den_h(K, N), num_w(R, K), den_w(R, K);  // reused: the matrices are large
  for (int it = 0; it < options.iterations; ++it) {
    mwh.noalias() = w * h;
    mwh.array() *= m.array();
    num_h.noalias() = w.transpose() * mx, den_h.noalias() = w.transpose() * mwh;
    h.array() *= num_h.array() / den_h.array().max(tiny);
    mwh.noalias() = w * h;
    mwh.array() *= m.array();
    num_w.noalias() = mx * h.transpose(), den_w.noalias() = mwh * h.transpose();
    w.array() *= num_w.array() / den_w.array().max(tiny);
  }
  const double err = (m.cwiseSqrt().cwiseProduct(x - w * h)).squaredNorm(), total = mx.cwiseProduct(x).sum();
  training_error_ = total > 0 ? std::sqrt(err / total) : 0.0;
  basis_ = std::move(w);
}

void BtfHoleFiller::fill(ResampledBlock& block) const {
  if (block.rows != static_cast<std::size_t>(basis_.rows())) throw std::invalid_argument("BtfHoleFiller: the block's sampling differs from the basis'");
  parallel_for_dynamic(block.texels, 8, [&](std::size_t b, std::size_t e) {
    for (std::size_t t = b; t < e; ++t) fill_texel(&block.values[t * block.rows * block.bands], &block.confidence[t * block.rows], block.bands);
  });
}

void BtfHoleFiller::fill_texel(float* values, const float* confidence, std::size_t bands) const {
  const auto R = basis_.rows(), K = basis_.cols();
  Eigen::VectorXf x(R), c(R);
  for (Eigen::Index r = 0; r < R; ++r) x(r) = values[static_cast<std::size_t>(r) * bands + reference_], c(r) = std::clamp(confidence[r], 0.0f, 1.0f);
  // The mean ABRDF scaled to this texel's confident rows: the prior's target.
  const float mm = c.dot(mean_.cwiseProduct(mean_)), scale = mm > 0 ? c.dot(mean_.cwiseProduct(x)) / mm : 0.0f;
  const Eigen::VectorXf prior_weight = static_cast<float>(options_.prior) * (Eigen::VectorXf::Ones(R) - c);
  const Eigen::VectorXf a = c + prior_weight;
  const Eigen::VectorXf target = (c.cwiseProduct(x) + prior_weight.cwiseProduct(scale * mean_)).cwiseQuotient(a.cwiseMax(1e-12f));
  // min Σ a (target − W h)², h ≥ 0: the K × K normal equations by projected coordinate descent.
  // The rows × K product goes through a buffer per thread: a temporary this size per texel would
  // be mapped and faulted in each time.
  thread_local Eigen::MatrixXf aw;
  aw = basis_.array().colwise() * a.array();
  const Eigen::MatrixXd gram = (basis_.transpose() * aw).cast<double>();
  const Eigen::VectorXd rhs = (aw.transpose() * target).cast<double>();
  Eigen::VectorXd h = Eigen::VectorXd::Zero(K);
  for (int sweep = 0; sweep < 200; ++sweep) {
    double change = 0;
    for (Eigen::Index k = 0; k < K; ++k) {
      if (gram(k, k) <= 0) continue;
      const double next = std::max(0.0, h(k) + (rhs(k) - gram.row(k).dot(h)) / gram(k, k));
      change = std::max(change, std::abs(next - h(k))), h(k) = next;
    }
    if (change < 1e-9 * (1 + h.cwiseAbs().maxCoeff())) break;
  }
  const Eigen::VectorXf projection = basis_ * h.cast<float>();
  // Ratios of the other bands to the reference, kept; where the reference is 0, the texel's mean ratio.
  std::vector<double> mean_ratio(bands, 0.0);
  double counted = 0;
  for (Eigen::Index r = 0; r < R; ++r)
    if (x(r) > 1e-8f) {
      for (std::size_t b = 0; b < bands; ++b) mean_ratio[b] += values[static_cast<std::size_t>(r) * bands + b] / x(r);
      ++counted;
    }
  for (double& m : mean_ratio) m = counted > 0 ? m / counted : 0.0;
  for (Eigen::Index r = 0; r < R; ++r) {
    const float keep = std::min(1.0f, c(r) / static_cast<float>(options_.trusted));
    const float filled = keep * x(r) + (1 - keep) * std::max(0.0f, projection(r));
    float* v = values + static_cast<std::size_t>(r) * bands;
    for (std::size_t b = 0; b < bands; ++b) {
      const double ratio = x(r) > 1e-8f ? v[b] / x(r) : mean_ratio[b];
      v[b] = b == reference_ ? filled : static_cast<float>(filled * ratio);
    }
  }
}

}  // namespace spax
