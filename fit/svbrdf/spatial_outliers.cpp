#include "fit/svbrdf/spatial_outliers.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "spectral/median.hpp"

namespace spax {
namespace {

constexpr int kFeatures = 11, kFirstLobeFeature = 6;
// The smallest tolerance per feature: 20 % in kd, 50 % in ks and α, a logit unit of F0.
constexpr std::array<double, kFeatures> kFloor = {0.2, 0.2, 0.2, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 1.0};

struct TexelFeatures {
  std::array<float, kFeatures> value;
  float specular;  // ks̄ / (ks̄ + 0.05): how much its lobe's features say
};

TexelFeatures features_of(const SvbrdfWard& m, std::size_t t) {
  TexelFeatures f{};
  const std::size_t n = m.grid().count;
  double ks_mean = 0;
  for (int g = 0; g < 3; ++g) {
    const std::size_t begin = g * n / 3, end = (g + 1) * n / 3;
    double kd = 0, ks = 0;
    for (std::size_t k = begin; k < end; ++k) kd += m.kd[t * n + k], ks += m.ks[t * n + k];
    kd /= static_cast<double>(end - begin), ks /= static_cast<double>(end - begin);
    f.value[g] = static_cast<float>(std::log(std::max(kd, 0.0) + 0.005)), f.value[3 + g] = static_cast<float>(std::log(std::max(ks, 0.0) + 0.005));
    ks_mean += ks / 3;
  }
  const double ax = m.alpha_x[t], ay = m.alpha_y[t], anisotropy = std::log(ay / ax), phi = m.phi[t];
  const double f0 = std::clamp(static_cast<double>(m.f0[t]), 1e-4, 1 - 1e-4);
  f.value[6] = static_cast<float>(std::log(ax)), f.value[7] = static_cast<float>(std::log(ay));
  f.value[8] = static_cast<float>(anisotropy * std::cos(2 * phi)), f.value[9] = static_cast<float>(anisotropy * std::sin(2 * phi));
  f.value[10] = static_cast<float>(std::log(f0 / (1 - f0)));
  f.specular = static_cast<float>(std::max(ks_mean, 0.0) / (std::max(ks_mean, 0.0) + 0.05));
  return f;
}

// The difference of two texels' features, the lobe's weighted by the less specular of the two.
std::array<double, kFeatures> difference(const TexelFeatures& a, const TexelFeatures& b) {
  std::array<double, kFeatures> d;
  const double w = std::min(a.specular, b.specular);
  for (int i = 0; i < kFeatures; ++i) d[i] = (a.value[i] - b.value[i]) * (i >= kFirstLobeFeature ? w : 1.0);
  return d;
}

}  // namespace

std::vector<std::uint8_t> spatial_outliers(const SvbrdfWard& maps, const std::vector<std::uint8_t>& tested, const std::vector<std::uint8_t>& reference) {
  const std::size_t w = maps.width(), h = maps.height(), texels = w * h;
  std::vector<TexelFeatures> f(texels);
  for (std::size_t t = 0; t < texels; ++t)
    if (tested[t] || reference[t]) f[t] = features_of(maps, t);
  // Robust σ of each feature's difference between neighbouring reference texels (right, down).
  std::array<std::vector<double>, kFeatures> diffs;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t t = y * w + x;
      if (!reference[t]) continue;
      for (const std::size_t n : {x + 1 < w ? t + 1 : t, y + 1 < h ? t + w : t}) {
        if (n == t || !reference[n]) continue;
        const auto d = difference(f[t], f[n]);
        for (int i = 0; i < kFeatures; ++i) diffs[i].push_back(std::abs(d[i]));
      }
    }
  std::array<double, kFeatures> tolerance;
  for (int i = 0; i < kFeatures; ++i) tolerance[i] = std::max(6 * 1.4826 * median(std::move(diffs[i]), 0.0), kFloor[i]);

  std::vector<std::uint8_t> outlier(texels, 0);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t t = y * w + x;
      if (!tested[t]) continue;
      int neighbours = 0, agreeing = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const std::ptrdiff_t nx = static_cast<std::ptrdiff_t>(x) + dx, ny = static_cast<std::ptrdiff_t>(y) + dy;
          if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= static_cast<std::ptrdiff_t>(w) || ny >= static_cast<std::ptrdiff_t>(h)) continue;
          const std::size_t n = static_cast<std::size_t>(ny) * w + static_cast<std::size_t>(nx);
          if (!reference[n]) continue;
          ++neighbours;
          const auto d = difference(f[t], f[n]);
          double sum = 0;
          for (int i = 0; i < kFeatures; ++i) sum += (d[i] / tolerance[i]) * (d[i] / tolerance[i]);
          agreeing += sum / kFeatures < 1;
        }
      outlier[t] = neighbours >= 3 && agreeing == 0;
    }
  return outlier;
}

}  // namespace spax
