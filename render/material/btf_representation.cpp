#include "render/material/btf_representation.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"

namespace spax {

BtfDfmfRepresentation::BtfDfmfRepresentation(DfmfBtf btf, const WavelengthGrid& grid, Eigen::MatrixXf basis)
    : btf_(std::move(btf)), grid_(grid), basis_(std::move(basis)), views_(btf_.views), lights_(btf_.lights) {
  btf_.validate("btf-dfmf");
  if (basis_.rows() != static_cast<Eigen::Index>(grid_.count) || basis_.cols() != static_cast<Eigen::Index>(btf_.channels.size()))
    throw InputError("btf-dfmf: the spectral basis is " + std::to_string(basis_.rows()) + " × " + std::to_string(basis_.cols()) + ", not " +
                     std::to_string(grid_.count) + " wavelengths × " + std::to_string(btf_.channels.size()) + " channels");
  if (!basis_.allFinite()) throw InputError("btf-dfmf: the spectral basis has values that are not finite");
  for (const BtfDirection& l : btf_.lights)
    light_cosine_.push_back(btf_.cosine_in_data ? static_cast<float>(1 / std::max(std::cos(static_cast<double>(l.theta)), 0.05)) : 1.0f);
}

void BtfDfmfRepresentation::values(std::size_t t, const Vec3& wi, const Vec3& wo, std::span<double> out) const {
  std::fill(out.begin(), out.end(), 0.0);
  const DirectionWeights view = views_.weights(wo), light = lights_.weights(wi);
  const std::size_t n = btf_.channels.size();
  float decoded[64];
  std::vector<float> big;
  float* d = decoded;
  if (n > 64) big.resize(n), d = big.data();
  for (int a = 0; a < view.count; ++a)
    for (int b = 0; b < light.count; ++b) {
      const double w = view.weight[a] * light.weight[b];
      if (w == 0) continue;
      btf_.decode(t, view.index[a], light.index[b], d);
      const double scale = w * light_cosine_[light.index[b]];
      for (std::size_t i = 0; i < n; ++i) out[i] += scale * d[i];
    }
}

void BtfDfmfRepresentation::weights(std::size_t x, std::size_t y, const Vec3& wi, const Vec3& wo, std::span<double> c) const {
  values(y * btf_.width + x, wi, wo, c);
  for (double& v : c) v = std::max(v, 0.0) / M_PI;
}

}  // namespace spax
