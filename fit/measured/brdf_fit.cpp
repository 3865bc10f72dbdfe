#include "fit/measured/brdf_fit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "render/brdf/blinn_phong.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

WardFitSettings ward_settings(const BrdfFitOptions& o) {
  WardFitSettings s;
  s.variant = o.variant, s.fresnel = o.fresnel, s.isotropic = o.isotropic, s.epsilon = o.epsilon;
  s.fit_normal = false;  // a measured sample is flat and aligned with the instrument's frame
  s.max_iterations = 200;
  return s;
}

Eigen::Matrix3d frame_about_z(double phi) { return Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// Each point in each channel as a sample the texel fit takes (σ = 0: the metric is relative alone).
WardObservations observations(const BrdfPoints& p, double epsilon) {
  std::vector<Sample> samples;
  samples.reserve(p.points() * p.channels);
  for (std::size_t i = 0; i < p.points(); ++i)
    for (std::size_t c = 0; c < p.channels; ++c)
      samples.push_back({p.wi[i].cast<float>(), p.wo[i].cast<float>(), static_cast<float>(p.value[i * p.channels + c]), std::numeric_limits<float>::infinity(),
                         static_cast<std::uint16_t>(c)});
  WardObservations obs;
  obs.assign(samples, p.channels, epsilon);
  return obs;
}

// The starts of the Ward fit: lobe widths from mirror-like to matte, and for an anisotropic lobe
// elongated ones along four axes; F0 low and high with Fresnel.
std::vector<WardShape> ward_starts(const BrdfFitOptions& o) {
  std::vector<WardShape> starts;
  for (double a : {0.01, 0.03, 0.08, 0.2, 0.5})
    for (double f0 : o.fresnel ? std::vector<double>{0.04, 0.5} : std::vector<double>{0.04}) {
      starts.push_back({Eigen::Matrix3d::Identity(), a, a, f0});
      if (!o.isotropic)
        for (double phi : {0.0, M_PI / 4, M_PI / 2, 3 * M_PI / 4}) starts.push_back({frame_about_z(phi), a, 2.5 * a, f0});
    }
  return starts;
}

// Per channel, kd ≥ 0 and ks ≥ 0 minimising Σ ((kd a + ks s − y) w)² (2 × 2 least squares on the box).
void nonnegative_pair(double aa, double as, double ss, double ay, double sy, double& kd, double& ks) {
  const double det = aa * ss - as * as;
  if (det > 1e-12 * aa * ss) {
    kd = (ss * ay - as * sy) / det, ks = (aa * sy - as * ay) / det;
    if (kd >= 0 && ks >= 0) return;
  }
  const double kd_only = aa > 0 ? std::max(ay / aa, 0.0) : 0.0, ks_only = ss > 0 ? std::max(sy / ss, 0.0) : 0.0;
  // Of the two edges, the lower cost (the cost up to a constant: k² aa − 2 k ay).
  if (kd_only * kd_only * aa - 2 * kd_only * ay <= ks_only * ks_only * ss - 2 * ks_only * sy) kd = kd_only, ks = 0;
  else kd = 0, ks = ks_only;
}

// Blinn-Phong at exponent e: kd, ks per channel in closed form; returns Σ residual².
double blinn_phong_at(const BrdfPoints& p, double e, double epsilon, std::vector<double>& kd, std::vector<double>& ks) {
  const std::size_t nc = p.channels;
  std::vector<double> aa(nc), as(nc), ss(nc), ay(nc), sy(nc), yy(nc);
  for (std::size_t i = 0; i < p.points(); ++i) {
    const double a = p.wi[i].z(), s = M_PI * a * BlinnPhongLobe{e}.eval(p.wi[i], p.wo[i]);
    for (std::size_t c = 0; c < nc; ++c) {
      const double y = p.value[i * nc + c], w = 1 / (std::max(y, 0.0) + epsilon), w2 = w * w;
      aa[c] += a * a * w2, as[c] += a * s * w2, ss[c] += s * s * w2, ay[c] += a * y * w2, sy[c] += s * y * w2, yy[c] += y * y * w2;
    }
  }
  kd.resize(nc), ks.resize(nc);
  double cost = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    nonnegative_pair(aa[c], as[c], ss[c], ay[c], sy[c], kd[c], ks[c]);
    cost += std::max(yy[c] + kd[c] * kd[c] * aa[c] + ks[c] * ks[c] * ss[c] + 2 * kd[c] * ks[c] * as[c] - 2 * kd[c] * ay[c] - 2 * ks[c] * sy[c], 0.0);
  }
  return cost;
}

BrdfFit fit_blinn_phong(const BrdfPoints& p, const BrdfFitOptions& o) {
  // The cost over ln Ke: a grid from 1 to 10⁵, then golden-section search in the best bracket.
  BrdfFit fit;
  fit.options = o;
  std::vector<double> kd, ks;
  const int n = 41;
  std::vector<double> grid(n), cost(n);
  for (int i = 0; i < n; ++i) grid[i] = std::log(1e5) * i / (n - 1), cost[i] = blinn_phong_at(p, std::exp(grid[i]), o.epsilon, kd, ks);
  const int best = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  double lo = grid[std::max(best - 1, 0)], hi = grid[std::min(best + 1, n - 1)];
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = blinn_phong_at(p, std::exp(x1), o.epsilon, kd, ks), f2 = blinn_phong_at(p, std::exp(x2), o.epsilon, kd, ks);
  for (int it = 0; it < 60 && hi - lo > 1e-7; ++it) {
    if (f1 < f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = blinn_phong_at(p, std::exp(x1), o.epsilon, kd, ks);
    else lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = blinn_phong_at(p, std::exp(x2), o.epsilon, kd, ks);
  }
  double e = std::exp(0.5 * (lo + hi));
  if (cost[best] < blinn_phong_at(p, e, o.epsilon, kd, ks)) e = std::exp(grid[best]);
  blinn_phong_at(p, e, o.epsilon, fit.kd, fit.ks);
  fit.exponent = e, fit.starts = n, fit.best_start = best;
  return fit;
}

}  // namespace

std::string brdf_metric_text(double epsilon) {
  return "sqrt(mean over points and channels of ((m - y) / (y + eps))^2), m and y = pi f cos(theta_i), eps = " + format_number(epsilon);
}

BrdfFit fit_brdf(const BrdfPoints& p, const BrdfFitOptions& o) {
  if (p.points() == 0 || p.channels == 0 || p.value.size() != p.points() * p.channels) throw std::invalid_argument("fit_brdf: no points, or values of the wrong size");
  BrdfFit fit;
  if (o.model == BrdfModel::BlinnPhong) {
    fit = fit_blinn_phong(p, o);
  } else {
    const WardFitSettings settings = ward_settings(o);
    const WardObservations obs = observations(p, o.epsilon);
    const std::vector<WardShape> starts = ward_starts(o);
    std::vector<WardTexelFit> fits(starts.size());
    parallel_for_dynamic(starts.size(), 1, [&](std::size_t begin, std::size_t end) {
      WardFitWorkspace work;
      for (std::size_t k = begin; k < end; ++k) fits[k] = fit_ward_texel(obs, starts[k], settings, work);
    });
    // The lowest cost; ties (the same minimum reached from several starts) go to the first.
    std::size_t best = 0;
    for (std::size_t k = 1; k < fits.size(); ++k)
      if (fits[k].cost < fits[best].cost * (1 - 1e-12)) best = k;
    const WardTexelFit& w = fits[best];
    fit.options = o;
    fit.alpha_x = w.shape.alpha_x, fit.alpha_y = w.shape.alpha_y, fit.f0 = o.fresnel ? w.shape.f0 : 0.0;
    fit.phi = o.isotropic ? 0.0 : std::remainder(std::atan2(w.shape.frame(1, 0), w.shape.frame(0, 0)), M_PI);
    if (o.isotropic) fit.alpha_y = fit.alpha_x = std::sqrt(w.shape.alpha_x * w.shape.alpha_y);
    fit.kd = w.kd, fit.ks = w.ks;
    fit.starts = static_cast<int>(starts.size()), fit.best_start = static_cast<int>(best);
  }
  brdf_fit_errors(fit, p, fit.rel_rmse, fit.rel_rmse_per_channel);
  return fit;
}

double brdf_fit_value(const BrdfFit& f, std::size_t c, const Eigen::Vector3d& wi, const Eigen::Vector3d& wo) {
  if (wi.z() <= 0 || wo.z() <= 0) return 0;
  if (f.options.model == BrdfModel::BlinnPhong) return wi.z() * (f.kd[c] + M_PI * f.ks[c] * BlinnPhongLobe{f.exponent}.eval(wi, wo));
  WardShape shape{frame_about_z(f.phi), f.alpha_x, f.alpha_y, f.f0};
  WardFitSettings s = ward_settings(f.options);
  return ward_model_value(shape, f.kd[c], f.ks[c], s, wi, wo);
}

void brdf_fit_errors(const BrdfFit& f, const BrdfPoints& p, double& rel_rmse, std::vector<double>& per_channel) {
  per_channel.assign(p.channels, 0.0);
  double all = 0;
  for (std::size_t i = 0; i < p.points(); ++i)
    for (std::size_t c = 0; c < p.channels; ++c) {
      const double y = p.value[i * p.channels + c];
      const double r = (brdf_fit_value(f, c, p.wi[i], p.wo[i]) - y) / (std::max(y, 0.0) + f.options.epsilon);
      per_channel[c] += r * r, all += r * r;
    }
  for (double& v : per_channel) v = std::sqrt(v / static_cast<double>(p.points()));
  rel_rmse = std::sqrt(all / static_cast<double>(p.points() * p.channels));
}

}  // namespace spax
