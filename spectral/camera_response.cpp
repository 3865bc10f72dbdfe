#include "spectral/camera_response.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "spectral/error.hpp"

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

// The merge's hat is zero within 2 % of either end: values next to clipping are clipped noise as
// often as not, and the long exposures' t² weight would let them dominate.
double merge_hat(std::size_t z, std::size_t levels) {
  const double margin = std::ceil(0.02 * static_cast<double>(levels - 1));
  return std::max(0.0, hat(z, levels) - margin);
}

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

// Pixels stratified over the middle exposure's values, each with at least two usable readings.
std::vector<std::size_t> chosen_pixels(std::span<const ResponseBracket> brackets, const Binning& b, const ResponseOptions& options,
                                       const char* who) {
  const std::size_t n_exposures = brackets.size(), pixels = brackets[0].values.size();
  const ResponseBracket& middle = brackets[n_exposures / 2];
  std::vector<std::vector<std::size_t>> by_bin(b.bins);
  for (std::size_t p = 0; p < pixels; ++p) {
    std::size_t usable = 0;
    for (const ResponseBracket& e : brackets) usable += hat(b.bin(e.values[p]), b.bins) > 0;
    if (usable >= 2) by_bin[b.bin(middle.values[p])].push_back(p);
  }
  const std::size_t wanted = options.samples ? options.samples : 8 * b.bins / (n_exposures - 1) + 50;
  std::size_t occupied = 0;
  for (const auto& v : by_bin) occupied += !v.empty();
  if (occupied == 0) throw InputError(std::string(who) + ": no pixel has two usable (not clipped) values across the exposures");
  const std::size_t per_bin = (wanted + occupied - 1) / occupied;
  std::vector<std::size_t> chosen;
  for (const auto& v : by_bin)
    for (std::size_t k = 0; k < std::min(per_bin, v.size()); ++k) chosen.push_back(v[k * v.size() / std::min(per_bin, v.size())]);
  return chosen;
}

// Debevec & Malik's system: least squares in g(0..bins−1) and ln E_i per chosen pixel, rows
// w(z)·(g(z) − ln E_i) = w(z)·ln t, smoothness rows λ·w(z)·g''(z) = 0 and g(mid) = 0, solved
// through its normal equations.
std::vector<double> solve_debevec(std::span<const ResponseBracket> brackets, const Binning& b, const std::vector<std::size_t>& chosen,
                                  double lambda) {
  const std::size_t n = chosen.size(), unknowns = b.bins + n;
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(unknowns), static_cast<Eigen::Index>(unknowns));
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(unknowns));
  for (std::size_t i = 0; i < n; ++i)
    for (const ResponseBracket& e : brackets) {
      const std::size_t z = b.bin(e.values[chosen[i]]);
      const double w2 = hat(z, b.bins) * hat(z, b.bins), lt = std::log(e.exposure_s);
      const Eigen::Index u = static_cast<Eigen::Index>(z), v = static_cast<Eigen::Index>(b.bins + i);
      normal(u, u) += w2, normal(v, v) += w2, normal(u, v) -= w2, normal(v, u) -= w2;
      rhs(u) += w2 * lt, rhs(v) -= w2 * lt;
    }
  for (std::size_t z = 1; z + 1 < b.bins; ++z) {
    const double s = lambda * hat(z, b.bins);
    const Eigen::Index idx[3] = {static_cast<Eigen::Index>(z - 1), static_cast<Eigen::Index>(z), static_cast<Eigen::Index>(z + 1)};
    const double coef[3] = {s, -2 * s, s};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) normal(idx[r], idx[c]) += coef[r] * coef[c];
  }
  const Eigen::Index mid = static_cast<Eigen::Index>(b.bins / 2);
  normal(mid, mid) += normal(mid, mid) + 1.0;  // g(mid) = 0 fixes the unknown scale
  normal.diagonal().array() += 1e-10 * normal.diagonal().maxCoeff();  // bins no pixel reached: smoothness alone
  const Eigen::VectorXd x = normal.ldlt().solve(rhs);
  if (!x.allFinite()) throw InputError("Debevec response: the system could not be solved (too few distinct values)");
  return std::vector<double>(x.data(), x.data() + b.bins);
}

double robertson_weight(std::size_t z, std::size_t bins) {
  const double centre = 0.5 * static_cast<double>(bins - 1);
  return (z == 0 || z + 1 == bins) ? 0.0 : std::exp(-4.0 * std::pow((static_cast<double>(z) - centre) / centre, 2));
}

}  // namespace

CameraResponse recover_response_debevec(std::span<const ResponseBracket> brackets, std::size_t levels, const ResponseOptions& options) {
  check(brackets, levels, "Debevec response");
  const Binning b = binning(levels);
  const std::vector<std::size_t> chosen = chosen_pixels(brackets, b, options, "Debevec response");
  const std::vector<double> g = solve_debevec(brackets, b, chosen, options.smoothness * static_cast<double>(b.bins) / 256.0);
  return expand(g, b);
}

CameraResponse recover_response_robertson(std::span<const ResponseBracket> brackets, std::size_t levels, const ResponseOptions& options) {
  check(brackets, levels, "Robertson response");
  const Binning b = binning(levels);
  const std::size_t pixels = brackets[0].values.size();
  // At most ~2e5 pixels, taken at a fixed stride: the response has few unknowns.
  const std::size_t stride = std::max<std::size_t>(1, pixels / 200000);
  std::vector<std::size_t> used;
  for (std::size_t p = 0; p < pixels; p += stride) used.push_back(p);
  const std::size_t mid = b.bins / 2;
  std::vector<double> inverse(b.bins), x(used.size()), sum(b.bins), count(b.bins);
  for (std::size_t z = 0; z < b.bins; ++z) inverse[z] = std::max(static_cast<double>(z), 0.5) / static_cast<double>(mid);
  for (int iteration = 0; iteration < options.robertson_iterations; ++iteration) {
    for (std::size_t i = 0; i < used.size(); ++i) {  // irradiance given the response
      double num = 0, den = 0;
      for (const ResponseBracket& e : brackets) {
        const std::size_t z = b.bin(e.values[used[i]]);
        const double w = robertson_weight(z, b.bins);
        num += w * e.exposure_s * inverse[z], den += w * e.exposure_s * e.exposure_s;
      }
      x[i] = den > 0 ? num / den : -1;  // −1: no usable value
    }
    std::fill(sum.begin(), sum.end(), 0.0), std::fill(count.begin(), count.end(), 0.0);
    for (std::size_t i = 0; i < used.size(); ++i) {  // response given the irradiance
      if (x[i] < 0) continue;
      for (const ResponseBracket& e : brackets) {
        const std::size_t z = b.bin(e.values[used[i]]);
        sum[z] += e.exposure_s * x[i], count[z] += 1;
      }
    }
    for (std::size_t z = 0; z < b.bins; ++z)
      if (count[z] > 0) inverse[z] = sum[z] / count[z];
    if (!(inverse[mid] > 0)) throw InputError("Robertson response: no pixel reaches the middle value");
    const double norm = inverse[mid];
    for (double& v : inverse) v /= norm;
  }
  // Levels no pixel showed: interpolate ln I between neighbours that did (ends: nearest).
  std::vector<std::size_t> seen;
  for (std::size_t z = 0; z < b.bins; ++z)
    if (count[z] > 0 && inverse[z] > 0) seen.push_back(z);
  if (seen.size() < 2) throw InputError("Robertson response: fewer than two distinct usable values");
  std::vector<double> g(b.bins);
  for (std::size_t z = 0; z < b.bins; ++z) {
    auto hi = std::lower_bound(seen.begin(), seen.end(), z);
    if (hi == seen.end()) --hi;
    auto lo = hi == seen.begin() ? hi : std::prev(hi);
    const double f = (*hi == z || lo == hi) ? 1.0 : static_cast<double>(z - *lo) / static_cast<double>(*hi - *lo);
    g[z] = std::log(inverse[*lo]) + f * (std::log(inverse[*hi]) - std::log(inverse[*lo]));
  }
  for (std::size_t z = 1; z < b.bins; ++z) g[z] = std::max(g[z], g[z - 1]);  // a response never decreases
  return expand(g, b);
}

ResponseMerge merge_with_response(std::span<const ResponseBracket> brackets, const CameraResponse& response) {
  if (brackets.empty()) throw InputError("HDR merge: no exposures");
  const std::size_t levels = response.levels(), pixels = brackets[0].values.size();
  std::vector<double> inverse(levels), weight(levels);
  for (std::size_t z = 0; z < levels; ++z) inverse[z] = std::exp(response.g[z]), weight[z] = merge_hat(z, levels);
  ResponseMerge out;
  out.irradiance.resize(pixels);
  const ResponseBracket* shortest = &brackets[0];
  const ResponseBracket* longest = &brackets[0];
  for (const ResponseBracket& e : brackets) {
    if (e.exposure_s < shortest->exposure_s) shortest = &e;
    if (e.exposure_s > longest->exposure_s) longest = &e;
  }
  for (std::size_t p = 0; p < pixels; ++p) {
    double num = 0, den = 0;
    for (const ResponseBracket& e : brackets) {
      const std::uint16_t z = std::min<std::uint16_t>(e.values[p], static_cast<std::uint16_t>(levels - 1));
      num += weight[z] * e.exposure_s * inverse[z], den += weight[z] * e.exposure_s * e.exposure_s;
    }
    if (den > 0) {
      out.irradiance[p] = static_cast<float>(num / den);
    } else {
      ++out.unusable;
      const bool clipped = shortest->values[p] >= levels - 1;
      out.irradiance[p] = static_cast<float>(clipped ? inverse[levels - 1] / shortest->exposure_s : inverse[0] / longest->exposure_s);
    }
  }
  return out;
}

}  // namespace spax
