#include "spectral/astm_weights.hpp"

#include <cmath>

#include "spectral/error.hpp"

namespace spax {
namespace {

constexpr double kFirst = 360, kLast = 830;  // ASTM E308-15's tables

// ∏_{b ≠ a} (λ − x_b)/(x_a − x_b): the Lagrange coefficient of node a at λ.
double lagrange(const std::vector<double>& nodes, std::size_t a, double lambda) {
  double c = 1;
  for (std::size_t b = 0; b < nodes.size(); ++b)
    if (b != a) c *= (lambda - nodes[b]) / (nodes[a] - nodes[b]);
  return c;
}

}  // namespace

Eigen::Vector3d MeasuredIntervalWeights::xyz(std::span<const double> r) const {
  if (r.size() != wavelengths.size()) throw std::invalid_argument("MeasuredIntervalWeights::xyz: a reflectance on other wavelengths");
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < r.size(); ++i) v += Eigen::Vector3d(x[i], y[i], z[i]) * r[i];
  return v;
}

int regular_interval_nm(const std::vector<double>& w) {
  if (w.size() < 2) return 0;
  const double step = w[1] - w[0];
  if (!(step >= 1) || std::abs(step - std::round(step)) > 1e-9) return 0;
  for (std::size_t i = 1; i < w.size(); ++i)
    if (std::abs(w[i] - w[i - 1] - step) > 1e-9) return 0;
  return static_cast<int>(std::round(step));
}

MeasuredIntervalWeights astm_e308_weights(const Observer& observer, const SampledSpectrum& illuminant, double start, double end, int step, bool bandpass) {
  if (step < 2) throw InputError("ASTM E308 weights: an interval of " + std::to_string(step) + " nm (give 2 nm or more)");
  auto on_grid = [&](double w) { return w >= kFirst && w <= kLast && std::abs(std::remainder(w - kFirst, step)) < 1e-9; };
  if (!on_grid(start) || !on_grid(end) || !(end > start))
    throw InputError("ASTM E308 weights: " + format_number(start) + "-" + format_number(end) + " nm is not a range on the " + std::to_string(step) +
                     " nm grid through 360 nm within 360-830 nm");
  std::vector<double> nodes;
  for (double w = kFirst; w <= kLast + 1e-9; w += step) nodes.push_back(w);
  const std::size_t n = nodes.size();
  if (n < 4) throw InputError("ASTM E308 weights: an interval of " + std::to_string(step) + " nm leaves fewer than 4 wavelengths");
  std::vector<Eigen::Vector3d> w(n, Eigen::Vector3d::Zero());
  for (int l = static_cast<int>(kFirst); l <= static_cast<int>(kLast); ++l) {
    const double lambda = l;
    const Eigen::Vector3d s = illuminant.at(lambda, Extrapolation::Zero) *
                              Eigen::Vector3d(observer.xbar.at(lambda, Extrapolation::Zero), observer.ybar.at(lambda, Extrapolation::Zero), observer.zbar.at(lambda, Extrapolation::Zero));
    const std::size_t j = static_cast<std::size_t>((lambda - kFirst) / step);
    if (j >= n - 1) {  // a measured wavelength, or past the last one (an incomplete interval)
      w[n - 1] += s;
      continue;
    }
    if (std::abs(lambda - nodes[j]) < 1e-9) {
      w[j] += s;
      continue;
    }
    // The interval [nodes[j], nodes[j + 1]]: quadratic at either end of the range, cubic inside.
    const std::size_t first = j == 0 ? 0 : (j == n - 2 ? n - 3 : j - 1), count = (j == 0 || j == n - 2) ? 3 : 4;
    const std::vector<double> local(nodes.begin() + static_cast<std::ptrdiff_t>(first), nodes.begin() + static_cast<std::ptrdiff_t>(first + count));
    for (std::size_t a = 0; a < count; ++a) w[first + a] += lagrange(local, a, lambda) * s;
  }
  if (bandpass) {  // XYZ = Σ W_i R'_i = Σ_i (Bᵀ W)_i R_i
    const double alpha = 0.083;
    std::vector<Eigen::Vector3d> c(n, Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0 || i == n - 1) {
        c[i] += (1 + alpha) * w[i];
        c[i == 0 ? 1 : n - 2] -= alpha * w[i];
      } else {
        c[i] += (1 + 2 * alpha) * w[i];
        c[i - 1] -= alpha * w[i], c[i + 1] -= alpha * w[i];
      }
    }
    w = c;
  }
  double ysum = 0;
  for (const auto& v : w) ysum += v.y();
  const double k = 100 / ysum;
  MeasuredIntervalWeights out;
  const std::size_t i0 = static_cast<std::size_t>(std::lround((start - kFirst) / step)), i1 = static_cast<std::size_t>(std::lround((end - kFirst) / step));
  for (std::size_t i = i0; i <= i1; ++i) {
    Eigen::Vector3d v = w[i];
    if (i == i0)
      for (std::size_t o = 0; o < i0; ++o) v += w[o];
    if (i == i1)
      for (std::size_t o = i1 + 1; o < n; ++o) v += w[o];
    v *= k;
    out.wavelengths.push_back(nodes[i]), out.x.push_back(v.x()), out.y.push_back(v.y()), out.z.push_back(v.z());
  }
  out.white = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < out.x.size(); ++i) out.white += Eigen::Vector3d(out.x[i], out.y[i], out.z[i]);
  return out;
}

}  // namespace spax
