#include "fit/dichromatic/dichromatic_fit.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/parallel.hpp"

namespace spax {

DichromaticFit fit_dichromatic(const SampleStore& store, const PhotometricNormals& normals, std::uint16_t band, double threshold,
                               const std::vector<float>* exponent) {
  const std::size_t texels = store.texels();
  DichromaticFit out{std::vector<float>(texels, 0), std::vector<float>(texels, 0), std::vector<float>(texels, 0), std::vector<std::uint8_t>(texels, 0)};
  constexpr double kGrazing = 0.05;  // cos 87°
  constexpr std::size_t kMinLobeSamples = 3;
  parallel_for(texels, [&](std::size_t begin, std::size_t end) {
    std::vector<double> r, cos_h;  // cos_h holds ln(n·h)
    for (std::size_t t = begin; t < end; ++t) {
      const Eigen::Vector3f n = normals.normal[t];
      r.clear(), cos_h.clear();
      for (const Sample& s : store.of(t)) {
        if (s.band != band) continue;
        const double ci = n.dot(s.wi), co = n.dot(s.wo);
        if (ci < kGrazing || co < kGrazing) continue;
        r.push_back(s.value / ci);
        // ln(n·h), so that (n·h)^Ke = exp(Ke ln(n·h)) costs one exp per Ke tried, not a pow.
        cos_h.push_back(std::log(std::max(static_cast<double>(n.dot((s.wi + s.wo).normalized())), 1e-300)));
      }
      if (r.size() < 5) continue;
      // r = kd + π Ks (n·h)^Ke is linear in kd and Ks for a given Ke: solve those in closed form
      // (non-negative) on a log grid of Ke, then refine Ke by golden section around the best.
      // (The order-statistics recipe — kd from the mean without the minimum and maximum — fails
      // when a broad lobe holds many samples: kd 3× too high at Ke = 20 under a dense dome.)
      auto solve = [&](double ke, double& kd, double& ks) {
        double s11 = 0, s12 = 0, s22 = 0, b1 = 0, b2 = 0, rr = 0;
        std::size_t in_lobe = 0;
        for (std::size_t k = 0; k < r.size(); ++k) {
          const double g = M_PI * std::exp(ke * cos_h[k]);
          s11 += 1, s12 += g, s22 += g * g, b1 += r[k], b2 += g * r[k], rr += r[k] * r[k];
          in_lobe += g > 0.5 * M_PI;
        }
        // A lobe narrower than the sampling (under 3 samples above half its peak) is a spike
        // fitted to one reading, not a measurement of Ke: no specular term then.
        if (in_lobe < kMinLobeSamples) {
          kd = b1 / s11, ks = 0;
          return rr - b1 * b1 / s11 + (ke > 0 ? 1e-9 * rr : 0.0);
        }
        const double det = s11 * s22 - s12 * s12;
        ks = det > 1e-12 * s11 * s22 ? (s11 * b2 - s12 * b1) / det : 0.0;
        if (ks < 0) ks = 0;
        kd = std::max((b1 - s12 * ks) / s11, 0.0);
        if (kd == 0 && s22 > 0) ks = std::max(b2 / s22, 0.0);
        // Σ (r − kd − ks g)² from the same sums.
        return rr + kd * kd * s11 + ks * ks * s22 - 2 * kd * b1 - 2 * ks * b2 + 2 * kd * ks * s12;
      };
      double kd = 0, ks = 0;
      if (exponent) {
        const double ke = (*exponent)[t];
        if (ke > 0) solve(ke, kd, ks);
        else for (double v : r) kd += v / static_cast<double>(r.size());
        out.kd[t] = static_cast<float>(kd), out.ks[t] = static_cast<float>(ke > 0 ? ks : 0.0), out.ke[t] = static_cast<float>(ke), out.solved[t] = 1;
        continue;
      }
      double best_ke = 1, best_e = INFINITY;
      for (double log_ke = 0; log_ke <= std::log(1e4) + 1e-9; log_ke += std::log(1e4) / 40) {
        const double e = solve(std::exp(log_ke), kd, ks);
        if (e < best_e) best_e = e, best_ke = log_ke;
      }
      double lo = best_ke - std::log(1e4) / 40, hi = best_ke + std::log(1e4) / 40;
      const double golden = 0.5 * (std::sqrt(5.0) - 1);
      for (int it = 0; it < 40; ++it) {
        const double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
        if (solve(std::exp(a), kd, ks) < solve(std::exp(b), kd, ks)) hi = b;
        else lo = a;
      }
      const double ke = std::exp(0.5 * (lo + hi));
      solve(ke, kd, ks);
      out.kd[t] = static_cast<float>(kd), out.solved[t] = 1;
      // A highlight too faint to tell from noise leaves the texel Lambertian.
      const double peak = ks * M_PI;
      if (!(peak > threshold * (kd + peak))) {
        double mean = 0;
        for (double v : r) mean += v;
        out.kd[t] = static_cast<float>(mean / static_cast<double>(r.size()));
        continue;
      }
      out.ks[t] = static_cast<float>(ks), out.ke[t] = static_cast<float>(ke);
    }
  });
  return out;
}

}  // namespace spax
