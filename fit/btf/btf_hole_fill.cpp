#include "fit/btf/btf_hole_fill.hpp"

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
  const std::size_t band = training.bands == 1 ? 0 : reference_band;
  Eigen::MatrixXf x(R, N), m(R, N);
  for (Eigen::Index t = 0; t < N; ++t)
    for (Eigen::Index r = 0; r < R; ++r) {
      x(r, t) = training.values[(static_cast<std::size_t>(t) * training.rows + static_cast<std::size_t>(r)) * training.bands + band];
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
  // On all cores over fixed row ranges (partial sums added in range order, so the basis is the
  // same for any thread count); mwh = M ∘ (W H) is reused: the matrices are large.
  constexpr Eigen::Index kRanges = 16;
  auto rows_of = [&](Eigen::Index c) { return std::pair{R * c / kRanges, R * (c + 1) / kRanges - R * c / kRanges}; };
  Eigen::MatrixXf mwh(R, N), num_h(K, N), den_h(K, N);
  std::vector<Eigen::MatrixXf> num_part(kRanges), den_part(kRanges);
  auto weighted_product = [&](Eigen::Index r0, Eigen::Index n) {  // M ∘ (W H) on rows r0 … r0 + n − 1
    auto mwh_c = mwh.middleRows(r0, n);
    mwh_c.noalias() = w.middleRows(r0, n) * h;
    mwh_c.array() *= m.middleRows(r0, n).array();
    return mwh_c;
  };
  for (int it = 0; it < options.iterations; ++it) {
    parallel_for(kRanges, [&](std::size_t begin, std::size_t end) {
      for (auto c = static_cast<Eigen::Index>(begin); c < static_cast<Eigen::Index>(end); ++c) {
        const auto [r0, n] = rows_of(c);
        const auto mwh_c = weighted_product(r0, n);
        num_part[c].noalias() = w.middleRows(r0, n).transpose() * mx.middleRows(r0, n);
        den_part[c].noalias() = w.middleRows(r0, n).transpose() * mwh_c;
      }
    });
    num_h.setZero(), den_h.setZero();
    for (Eigen::Index c = 0; c < kRanges; ++c) num_h += num_part[c], den_h += den_part[c];
    h.array() *= num_h.array() / den_h.array().max(tiny);
    parallel_for(kRanges, [&](std::size_t begin, std::size_t end) {
      for (auto c = static_cast<Eigen::Index>(begin); c < static_cast<Eigen::Index>(end); ++c) {
        const auto [r0, n] = rows_of(c);
        const auto mwh_c = weighted_product(r0, n);
        const Eigen::MatrixXf num_w = mx.middleRows(r0, n) * h.transpose(), den_w = mwh_c * h.transpose();
        w.middleRows(r0, n).array() *= num_w.array() / den_w.array().max(tiny);
      }
    });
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
  const auto trusted = static_cast<float>(options_.trusted);
  if ((c.array() >= trusted).all()) return;  // every pair keeps its interpolant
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
  // Ratios of the other bands to the reference, kept; where the reference is 0, the texel's mean
  // ratio (computed when first needed).
  std::vector<double> mean_ratio;
  auto mean_ratios = [&] {
    mean_ratio.assign(bands, 0.0);
    double counted = 0;
    for (Eigen::Index r = 0; r < R; ++r)
      if (x(r) > 1e-8f) {
        for (std::size_t b = 0; b < bands; ++b) mean_ratio[b] += values[static_cast<std::size_t>(r) * bands + b] / x(r);
        ++counted;
      }
    for (double& m : mean_ratio) m = counted > 0 ? m / counted : 0.0;
  };
  for (Eigen::Index r = 0; r < R; ++r) {
    if (c(r) >= trusted) continue;  // kept as it is
    const float keep = c(r) / trusted;
    const float filled = keep * x(r) + (1 - keep) * std::max(0.0f, projection(r));
    float* v = values + static_cast<std::size_t>(r) * bands;
    if (x(r) > 1e-8f) {
      const float scale = filled / x(r);
      for (std::size_t b = 0; b < bands; ++b) v[b] = b == reference_ ? filled : v[b] * scale;
      continue;
    }
    if (mean_ratio.empty()) mean_ratios();
    for (std::size_t b = 0; b < bands; ++b) v[b] = b == reference_ ? filled : static_cast<float>(filled * mean_ratio[b]);
  }
}

}  // namespace spax
