#include "spectral/camera/camera_response.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

constexpr std::size_t kMaxSolveLevels = 256;  // bins for the solves; g is interpolated back to every level

void check(std::span<const ResponseBracket> brackets, std::size_t levels, const char* who) {
  if (levels < 4 || levels > 65536) throw InputError(std::string(who) + ": " + std::to_string(levels) + " levels; use 4..65536");
  if (brackets.size() < 2) throw InputError(std::string(who) + ": response recovery needs at least 2 exposures");
  for (std::size_t i = 0; i < brackets.size(); ++i) {
    if (brackets[i].values.size() != brackets[0].values.size() || brackets[i].values.empty())
      throw InputError(std::string(who) + ": exposure " + std::to_string(i + 1) + " has a different size");
    if (!(brackets[i].exposure_s > 0 && std::isfinite(brackets[i].exposure_s)))
      throw InputError(std::string(who) + ": exposure " + std::to_string(i + 1) + " has time " + format_number(brackets[i].exposure_s));
  }
}

// Hat weight of Debevec & Malik on bins 0..bins−1: zero at both ends.
double hat(std::size_t z, std::size_t bins) { return static_cast<double>(std::min(z, bins - 1 - z)); }

struct Binning {
  std::size_t levels, bins;
  std::size_t bin(std::uint16_t z) const { return bins == levels ? z : static_cast<std::size_t>(z) * bins / levels; }
  // The level at a bin's centre, for interpolating g back.
  double centre(std::size_t b) const { return bins == levels ? static_cast<double>(b) : (b + 0.5) * static_cast<double>(levels) / bins - 0.5; }
};

Binning binning(std::size_t levels) { return {levels, std::min(levels, kMaxSolveLevels)}; }

// g on every level from g on the bins (linear between bin centres, constant slope beyond).
CameraResponse expand(const std::vector<double>& g_bins, const Binning& b) {
  CameraResponse r;
  r.g.resize(b.levels);
  if (b.bins == b.levels) {
    r.g = g_bins;
    return r;
  }
  for (std::size_t z = 0; z < b.levels; ++z) {
    const double pos = (z + 0.5) * static_cast<double>(b.bins) / b.levels - 0.5;
    const std::size_t k = static_cast<std::size_t>(std::clamp(std::floor(pos), 0.0, static_cast<double>(b.bins - 2)));
    const double f = pos - static_cast<double>(k);
    r.g[z] = g_bins[k] + f * (g_bins[k + 1] - g_bins[k]);
  }
  return r;
}

}  // namespace

CameraResponse linear_response(std::size_t levels) {
  CameraResponse r;
  r.g.resize(levels);
  const double top = static_cast<double>(levels - 1);
  for (std::size_t z = 0; z < levels; ++z) r.g[z] = std::log(std::max(static_cast<double>(z), 0.5) / top);
  return r;
}

namespace {

// min ½ xᵀHx − fᵀx subject to x ≥ 0, by the active-set method of Lawson & Hanson (1974) on the
// normal equations, started with every variable free at a feasible x0 > 0 (the increments of a
// response are positive almost everywhere, so few leave the free set).
Eigen::VectorXd nonnegative_qp(const Eigen::MatrixXd& H, const Eigen::VectorXd& f, Eigen::VectorXd x) {
  const Eigen::Index n = f.size();
  std::vector<bool> free(static_cast<std::size_t>(n), true);
  const double tolerance = 1e-12 * std::max(1.0, f.cwiseAbs().maxCoeff());
  for (Eigen::Index outer = 0; outer <= 3 * n; ++outer) {
    while (true) {  // the free variables' unconstrained optimum, stepped back to stay feasible
      std::vector<Eigen::Index> idx;
      for (Eigen::Index i = 0; i < n; ++i)
        if (free[static_cast<std::size_t>(i)]) idx.push_back(i);
      Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
      if (!idx.empty()) {
        const Eigen::Index m = static_cast<Eigen::Index>(idx.size());
        Eigen::MatrixXd Hf(m, m);
        Eigen::VectorXd ff(m);
        for (Eigen::Index a = 0; a < m; ++a) {
          ff(a) = f(idx[a]);
          for (Eigen::Index b = 0; b < m; ++b) Hf(a, b) = H(idx[a], idx[b]);
        }
        const Eigen::VectorXd sf = Hf.ldlt().solve(ff);
        for (Eigen::Index a = 0; a < m; ++a) s(idx[a]) = sf(a);
      }
      double alpha = 1;
      for (Eigen::Index i : idx)
        if (s(i) <= 0) alpha = std::min(alpha, x(i) / (x(i) - s(i)));
      if (alpha >= 1) {
        x = s;
        break;
      }
      x += alpha * (s - x);
      for (Eigen::Index i : idx)
        if (x(i) <= 0) x(i) = 0, free[static_cast<std::size_t>(i)] = false;
    }
    const Eigen::VectorXd gradient = f - H * x;  // Karush–Kuhn–Tucker: no bound variable wants to grow
    Eigen::Index best = -1;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!free[static_cast<std::size_t>(i)] && gradient(i) > tolerance && (best < 0 || gradient(i) > gradient(best))) best = i;
    if (best < 0) return x;
    free[static_cast<std::size_t>(best)] = true;
  }
  return x;
}

// Pixels at a fixed stride over the whole image with at least two usable values.
std::vector<std::size_t> chosen_pixels(std::span<const ResponseBracket> brackets, std::size_t levels, const ResponseOptions& options) {
  const std::size_t pixels = brackets[0].values.size(), margin = clip_margin(levels);
  const std::size_t limit = options.samples ? options.samples : 65536;
  const std::size_t stride = std::max<std::size_t>(1, (pixels + limit - 1) / limit);
  std::vector<std::size_t> chosen;
  for (std::size_t p = 0; p < pixels; p += stride) {
    std::size_t usable = 0;
    for (const ResponseBracket& e : brackets) usable += e.values[p] >= margin && e.values[p] + margin <= levels - 1;
    if (usable >= 2) chosen.push_back(p);
  }
  if (chosen.empty()) throw InputError("Debevec response: no pixel has two usable (not clipped) values across the exposures");
  return chosen;
}

// One solve of Debevec & Malik's system with per-bin row weights `weight` (squared below): the
// pixels' ln E eliminated, g = C d with d ≥ kMinIncrement and g(mid) = 0.
constexpr double kMinIncrement = 1e-4;  // ln units per bin: strictly increasing

std::vector<double> solve_debevec(std::span<const ResponseBracket> brackets, std::size_t levels, const Binning& b,
                                  const std::vector<std::size_t>& chosen, const std::vector<double>& weight, double lambda) {
  const Eigen::Index n = static_cast<Eigen::Index>(b.bins);
  const std::size_t margin = clip_margin(levels);
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Index> z;
  std::vector<double> w, lt;
  double total = 0;
  for (std::size_t p : chosen) {
    z.clear(), w.clear(), lt.clear();
    for (const ResponseBracket& e : brackets) {
      const std::uint16_t v = e.values[p];
      if (v < margin || v + margin > levels - 1) continue;
      const std::size_t bin = b.bin(v);
      z.push_back(static_cast<Eigen::Index>(bin)), w.push_back(weight[bin] * weight[bin]), lt.push_back(std::log(e.exposure_s));
    }
    double W = 0, a = 0;
    for (std::size_t j = 0; j < z.size(); ++j) W += w[j], a += w[j] * lt[j];
    if (!(W > 0)) continue;
    total += W;
    // Σ_j w_j (g(z_j) − ln t_j − u)² minimised over u: the weighted centring of the pixel's rows.
    for (std::size_t j = 0; j < z.size(); ++j) {
      Q(z[j], z[j]) += w[j];
      r(z[j]) += w[j] * lt[j] - w[j] * a / W;
      for (std::size_t k = 0; k < z.size(); ++k) Q(z[j], z[k]) -= w[j] * w[k] / W;
    }
  }
  // λ·w(z)·g''(z) with the paper's hat (at least 1, so the ends extrapolate linearly), relative
  // to the data's mean weight per bin so that λ does not depend on the number of pixels.
  const double half = 0.5 * static_cast<double>(b.bins), scale = lambda * total / static_cast<double>(b.bins);
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double s = std::max(hat(static_cast<std::size_t>(k), b.bins), 1.0) / half;
    const double c[3] = {1, -2, 1};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Q(k - 1 + i, k - 1 + j) += scale * s * s * c[i] * c[j];
  }
  // g(z) = Σ_{k<z} d_k − Σ_{k<mid} d_k: increments d ≥ kMinIncrement, g(mid) = 0.
  const Eigen::Index mid = n / 2;
  Eigen::MatrixXd C(n, n - 1);
  for (Eigen::Index zz = 0; zz < n; ++zz)
    for (Eigen::Index k = 0; k + 1 < n; ++k) C(zz, k) = (k < zz ? 1.0 : 0.0) - (k < mid ? 1.0 : 0.0);
  Eigen::MatrixXd H = C.transpose() * Q * C;
  H.diagonal().array() += 1e-12 * H.diagonal().maxCoeff();
  const Eigen::VectorXd floor = Eigen::VectorXd::Constant(n - 1, kMinIncrement);
  const Eigen::VectorXd f = C.transpose() * r - H * floor;
  const Eigen::VectorXd d = floor + nonnegative_qp(H, f, Eigen::VectorXd::Constant(n - 1, 0.02));
  const Eigen::VectorXd g = C * d;
  if (!g.allFinite()) throw InputError("Debevec response: the system could not be solved (too few distinct values)");
  return std::vector<double>(g.data(), g.data() + n);
}

}  // namespace

std::size_t clip_margin(std::size_t levels) { return static_cast<std::size_t>(std::ceil(0.01 * static_cast<double>(levels - 1))); }

CameraResponse recover_response_debevec(std::span<const ResponseBracket> brackets, std::size_t levels, const ResponseOptions& options) {
  check(brackets, levels, "Debevec response");
  const Binning b = binning(levels);
  const std::vector<std::size_t> chosen = chosen_pixels(brackets, levels, options);
  std::vector<double> weight(b.bins);
  for (std::size_t z = 0; z < b.bins; ++z) weight[z] = hat(z, b.bins) / (0.5 * static_cast<double>(b.bins));
  const std::vector<double> g = solve_debevec(brackets, levels, b, chosen, weight, options.smoothness);
  return expand(g, b);
}

namespace {

// The value a log exposure y gives through a non-decreasing g, and its derivative dz/dy
// (linear between levels; constant beyond the ends, with derivative 0).
struct Predicted {
  double value, slope;
};
Predicted predict(const std::vector<double>& g, double y) {
  const std::size_t n = g.size();
  if (y <= g.front()) return {0.0, 0.0};
  if (y >= g.back()) return {static_cast<double>(n - 1), 0.0};
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), y) - g.begin()) - 1;
  const double step = g[k + 1] - g[k];
  return step > 0 ? Predicted{static_cast<double>(k) + (y - g[k]) / step, 1 / step} : Predicted{static_cast<double>(k), 0.0};
}

}  // namespace

ResponseMerge merge_with_response(std::span<const ResponseBracket> brackets, const CameraResponse& response) {
  if (brackets.empty()) throw InputError("HDR merge: no exposures");
  const std::size_t levels = response.levels(), pixels = brackets[0].values.size(), margin = clip_margin(levels);
  const std::vector<double>& g = response.g;
  std::vector<double> weight(levels), log_time(brackets.size());
  for (std::size_t z = 0; z < levels; ++z) {  // 1/g'(z)²: a log residual's variance is g'² times the grey-level noise's
    const std::size_t lo = z > 0 ? z - 1 : 0, hi = std::min(z + 1, levels - 1);
    const double slope = (g[hi] - g[lo]) / static_cast<double>(hi - lo);
    weight[z] = (z >= margin && z + margin <= levels - 1 && slope > 0) ? 1 / (slope * slope) : 0.0;
  }
  const ResponseBracket* shortest = &brackets[0];
  const ResponseBracket* longest = &brackets[0];
  for (std::size_t i = 0; i < brackets.size(); ++i) {
    log_time[i] = std::log(brackets[i].exposure_s);
    if (brackets[i].exposure_s < shortest->exposure_s) shortest = &brackets[i];
    if (brackets[i].exposure_s > longest->exposure_s) longest = &brackets[i];
  }
  ResponseMerge out;
  out.irradiance.resize(pixels);
  std::vector<std::uint8_t> unusable(pixels, 0);
  parallel_for(pixels, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      double num = 0, den = 0;
      for (std::size_t i = 0; i < brackets.size(); ++i) {
        const std::size_t z = std::min<std::size_t>(brackets[i].values[p], levels - 1);
        num += weight[z] * (g[z] - log_time[i]), den += weight[z];
      }
      if (!(den > 0)) {
        unusable[p] = 1;
        const bool clipped = shortest->values[p] + margin > levels - 1;
        out.irradiance[p] = static_cast<float>(clipped ? std::exp(g[levels - 1]) / shortest->exposure_s : std::exp(g[0]) / longest->exposure_s);
        continue;
      }
      // Gauss–Newton in grey levels, each step halved until the sum of squares falls (the
      // residual is flat beyond the curve's ends, so full steps can overshoot).
      auto fit = [&](double y, double* jr, double* jj) {
        double sse = 0;
        for (std::size_t i = 0; i < brackets.size(); ++i) {
          const std::size_t z = std::min<std::size_t>(brackets[i].values[p], levels - 1);
          if (weight[z] == 0) continue;
          const Predicted f = predict(g, y + log_time[i]);
          const double r = static_cast<double>(z) - f.value;
          sse += r * r;
          if (jr) *jr += f.slope * r, *jj += f.slope * f.slope;
        }
        return sse;
      };
      double ln_e = num / den;
      for (int iteration = 0; iteration < 30; ++iteration) {
        double jr = 0, jj = 0;
        const double sse = fit(ln_e, &jr, &jj);
        if (!(jj > 0)) break;
        double step = std::clamp(jr / jj, -1.0, 1.0);
        while (std::abs(step) > 1e-9 && fit(ln_e + step, nullptr, nullptr) > sse) step *= 0.5;
        if (std::abs(step) <= 1e-9) break;
        ln_e += step;
        if (std::abs(step) < 1e-7) break;
      }
      out.irradiance[p] = static_cast<float>(std::exp(ln_e));
    }
  });
  for (std::uint8_t u : unusable) out.unusable += u;
  return out;
}

}  // namespace spax
