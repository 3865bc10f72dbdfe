#include "spectral/camera/photon_transfer.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"

namespace spax {

NoiseEstimate estimate_sensor_noise(std::span<const DarkSample> darks, std::span<const BracketPair> pairs) {
  NoiseEstimate out;
  // Dark variance: pooled over the dark frames, each about its own mean.
  double pooled = 0, dof = 0;
  for (const DarkSample& d : darks) {
    if (d.dn.size() < 2) continue;
    double mean = 0;
    for (std::uint16_t v : d.dn) mean += v;
    mean /= static_cast<double>(d.dn.size());
    double ss = 0;
    for (std::uint16_t v : d.dn) ss += (v - mean) * (v - mean);
    pooled += ss, dof += static_cast<double>(d.dn.size() - 1);
  }
  if (dof < 100) throw InputError("photon transfer: the gain and read noise are not in the manifest, and there are no dark frames to estimate them from");
  out.dark_variance = pooled / dof;

  struct Sample {
    double y, x, r, k;  // y: what the bins are sorted by, uncorrelated with r (see below)
  };
  // Pixels with no light (the background) carry no gain information, and sorted by y their x is
  // noise: keep y above 50 dark σ (a cut on y barely touches r, see below).
  const double floor = 50 * std::sqrt(out.dark_variance);
  std::vector<Sample> samples;
  for (const BracketPair& p : pairs)
    for (std::size_t i = 0; i < p.long_dn.size(); ++i) {
      const double l = p.long_dn[i], s = p.short_dn[i];
      if (l >= p.saturation_dn || s >= p.saturation_dn || l <= 0 || s <= 0) continue;
      const double ml = l - p.long_dark, ms = s - p.short_dark;
      if (ml + ms < floor) continue;
      samples.push_back({ml + ms, ml + p.ratio * p.ratio * ms, ml - p.ratio * ms, p.ratio});
    }
  if (samples.size() < 1000) throw InputError("photon transfer: fewer than 1000 pixels unclipped in two exposures to estimate the gain from");
  // Bins of equal count along the signal; in each, Var(r) − (1 + k²)c against mean x is a line
  // through 0 of slope 1/g. Weights: n / Var² (the sample variance's precision). The bins are cut
  // along y = (L − dL) + (S − dS): Cov(y, r) = var(L) − k var(S) = (1 − k)c, only read noise.
  // Cutting along x itself (Cov(x, r) grows with the signal) narrows r and biased g by ~4 %.
  std::sort(samples.begin(), samples.end(), [](const Sample& a, const Sample& b) { return a.y < b.y; });
  const std::size_t bins = 40, per = samples.size() / bins;
  double sxx = 0, sxy = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    const auto first = samples.begin() + static_cast<std::ptrdiff_t>(b * per), last = first + static_cast<std::ptrdiff_t>(per);
    double mx = 0, mr = 0, offset = 0;
    for (auto it = first; it != last; ++it) mx += it->x, mr += it->r, offset += (1 + it->k * it->k) * out.dark_variance;
    mx /= static_cast<double>(per), mr /= static_cast<double>(per), offset /= static_cast<double>(per);
    double var = 0;
    for (auto it = first; it != last; ++it) var += (it->r - mr) * (it->r - mr);
    var /= static_cast<double>(per - 1);
    if (mx <= 0) continue;
    const double w = static_cast<double>(per) / (var * var);
    sxx += w * mx * mx, sxy += w * mx * (var - offset);
  }
  if (!(sxy > 0)) throw InputError("photon transfer: the bracket residuals do not grow with the signal; is the sensor linear?");
  out.gain = sxx / sxy;
  out.read_noise = out.gain * std::sqrt(std::max(out.dark_variance - 1.0 / 12.0, 0.0));
  out.pixels = samples.size();
  return out;
}

}  // namespace spax
