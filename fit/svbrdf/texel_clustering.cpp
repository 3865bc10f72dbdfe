#include "fit/svbrdf/texel_clustering.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "spectral/error.hpp"

namespace spax {

TexelClusters cluster_texels(const std::vector<float>& features, std::size_t dims, const std::vector<std::uint8_t>& valid, std::size_t k,
                             std::uint64_t seed, int iterations) {
  if (dims == 0 || features.size() != valid.size() * dims) throw InputError("texel clustering: features do not match the texels");
  std::vector<std::size_t> use;
  for (std::size_t t = 0; t < valid.size(); ++t)
    if (valid[t]) use.push_back(t);
  if (k < 1 || use.size() < k)
    throw InputError("texel clustering: " + std::to_string(k) + " clusters from " + std::to_string(use.size()) + " usable texels");
  // Scale each dimension by its robust spread (1.4826 MAD), so no unit dominates.
  const std::size_t n = use.size();
  Eigen::MatrixXd x(n, dims);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < dims; ++d) x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d)) = features[use[i] * dims + d];
  Eigen::VectorXd scale(dims);
  for (std::size_t d = 0; d < dims; ++d) {
    std::vector<double> v(x.col(static_cast<Eigen::Index>(d)).data(), x.col(static_cast<Eigen::Index>(d)).data() + n);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2), v.end());
    const double median = v[n / 2];
    for (double& a : v) a = std::abs(a - median);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2), v.end());
    scale(static_cast<Eigen::Index>(d)) = std::max(1.4826 * v[n / 2], 1e-9);
  }
  const Eigen::MatrixXd z = x * scale.cwiseInverse().asDiagonal();

  // k-means++ seeding: each next centre drawn with probability ∝ squared distance to the nearest.
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd centres(k, dims);
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  std::size_t pick = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  for (std::size_t c = 0; c < k; ++c) {
    centres.row(static_cast<Eigen::Index>(c)) = z.row(static_cast<Eigen::Index>(pick));
    double total = 0;
    for (std::size_t i = 0; i < n; ++i)
      total += nearest[i] = std::min(nearest[i], (z.row(static_cast<Eigen::Index>(i)) - centres.row(static_cast<Eigen::Index>(c))).squaredNorm());
    if (total <= 0) break;
    double target = std::uniform_real_distribution<double>(0, total)(rng);
    for (pick = 0; pick + 1 < n && (target -= nearest[pick]) > 0; ++pick) {}
  }
  std::vector<std::size_t> assign(n, 0);
  for (int it = 0; it < iterations; ++it) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Index best = 0;
      (centres.rowwise() - z.row(static_cast<Eigen::Index>(i))).rowwise().squaredNorm().minCoeff(&best);
      changed = changed || assign[i] != static_cast<std::size_t>(best);
      assign[i] = static_cast<std::size_t>(best);
    }
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, dims);
    std::vector<std::size_t> count(k, 0);
    for (std::size_t i = 0; i < n; ++i) sum.row(static_cast<Eigen::Index>(assign[i])) += z.row(static_cast<Eigen::Index>(i)), ++count[assign[i]];
    for (std::size_t c = 0; c < k; ++c)
      if (count[c]) centres.row(static_cast<Eigen::Index>(c)) = sum.row(static_cast<Eigen::Index>(c)) / static_cast<double>(count[c]);
    if (!changed && it > 0) break;
  }
  TexelClusters out;
  out.label.assign(valid.size(), -1);
  out.sizes.assign(k, 0);
  for (std::size_t i = 0; i < n; ++i) out.label[use[i]] = static_cast<std::int32_t>(assign[i]), ++out.sizes[assign[i]];
  out.centres = centres * scale.asDiagonal();
  return out;
}

}  // namespace spax
