#include "render/brdf/ward_ggx_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace spax {
namespace {

struct LobeSample {
  Vec3 i, o;
  double weight;  // solid angle of i × cos² θi (the error is of cos-weighted reflectance)
  double ward;
};

// Views at θo 0…75° and φo 0…90° (the lobes are symmetric under x → −x and y → −y); for each,
// lights by the half-vector's slopes p = αx sinh u, q = αy sinh v (dense in the lobe, reaching
// far into GGX's tails), dωi = 4 (o·h) h_z³ dp dq.
std::vector<LobeSample> lobe_samples(const WardLobe& ward) {
  std::vector<LobeSample> out;
  const double du = 0.2;
  for (double theta_o : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0})
    for (double phi_o : {0.0, 30.0, 60.0, 90.0}) {
      if (theta_o == 0 && phi_o > 0) continue;
      const double t = theta_o * M_PI / 180, p = phi_o * M_PI / 180;
      const Vec3 o(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
      for (double u = -4; u <= 4 + 1e-9; u += du)
        for (double v = -4; v <= 4 + 1e-9; v += du) {
          const double sx = ward.alpha_x * std::sinh(u), sy = ward.alpha_y * std::sinh(v);
          const Vec3 h = Vec3(-sx, -sy, 1).normalized();
          const double oh = o.dot(h);
          if (oh <= 0) continue;
          const Vec3 i = 2 * oh * h - o;
          if (i.z() <= 1e-4) continue;
          const double area = ward.alpha_x * std::cosh(u) * du * ward.alpha_y * std::cosh(v) * du;
          const double solid_angle = 4 * oh * h.z() * h.z() * h.z() * area;
          out.push_back({i, o, solid_angle * i.z() * i.z(), ward.eval(i, o)});
        }
    }
  return out;
}

// The relative RMSE of scale × GGX against Ward, the scale in closed form (or 1).
std::pair<double, double> misfit(const std::vector<LobeSample>& samples, double gx, double gy, bool unit_scale) {
  double fg = 0, gg = 0, ff = 0;
  for (const LobeSample& s : samples) {
    const double g = ggx_lobe(gx, gy, s.i, s.o);
    fg += s.weight * s.ward * g, gg += s.weight * g * g, ff += s.weight * s.ward * s.ward;
  }
  const double scale = unit_scale ? 1.0 : gg > 0 ? fg / gg : 0;
  const double err = std::max(ff - 2 * scale * fg + scale * scale * gg, 0.0);
  return {ff > 0 ? std::sqrt(err / ff) : 0.0, scale};
}

constexpr double kMinAlpha = 1e-3, kMaxAlpha = 1.0;

double clamp_log_alpha(double l) { return std::clamp(l, std::log(kMinAlpha), std::log(kMaxAlpha)); }

const double kGridStep = std::log(1.02);

}  // namespace

double ggx_lobe(double ax, double ay, const Vec3& i, const Vec3& o) {
  if (i.z() <= 0 || o.z() <= 0) return 0;
  const Vec3 h = (i + o).normalized();
  const double k = h.x() * h.x() / (ax * ax) + h.y() * h.y() / (ay * ay) + h.z() * h.z();
  const double d = 1 / (M_PI * ax * ay * k * k);
  const double lo = std::sqrt(ax * ax * o.x() * o.x() + ay * ay * o.y() * o.y() + o.z() * o.z());
  const double li = std::sqrt(ax * ax * i.x() * i.x() + ay * ay * i.y() * i.y() + i.z() * i.z());
  const double v = 0.5 / (i.z() * lo + o.z() * li);
  return d * v;
}

GgxFit fit_ggx_to_ward(const WardLobe& ward, bool unit_scale) {
  const std::vector<LobeSample> samples = lobe_samples(ward);
  auto cost = [&](const std::array<double, 2>& x) { return misfit(samples, std::exp(x[0]), std::exp(x[1]), unit_scale).first; };
  // Nelder–Mead on (ln αx, ln αy) from the Ward α, steps of 20 %.
  std::array<std::array<double, 2>, 3> simplex;
  simplex[0] = {clamp_log_alpha(std::log(ward.alpha_x)), clamp_log_alpha(std::log(ward.alpha_y))};
  simplex[1] = {clamp_log_alpha(simplex[0][0] + 0.2), simplex[0][1]};
  simplex[2] = {simplex[0][0], clamp_log_alpha(simplex[0][1] + 0.2)};
  std::array<double, 3> value;
  for (int k = 0; k < 3; ++k) value[k] = cost(simplex[k]);
  auto clamped = [](std::array<double, 2> x) { return std::array<double, 2>{clamp_log_alpha(x[0]), clamp_log_alpha(x[1])}; };
  for (int iteration = 0; iteration < 200; ++iteration) {
    std::array<int, 3> order = {0, 1, 2};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return value[a] < value[b]; });
    const int best = order[0], mid = order[1], worst = order[2];
    const double size = std::max(std::abs(simplex[worst][0] - simplex[best][0]) + std::abs(simplex[worst][1] - simplex[best][1]),
                                 std::abs(simplex[mid][0] - simplex[best][0]) + std::abs(simplex[mid][1] - simplex[best][1]));
    if (size < 1e-4) break;
    const std::array<double, 2> centre = {(simplex[best][0] + simplex[mid][0]) / 2, (simplex[best][1] + simplex[mid][1]) / 2};
    auto along = [&](double t) { return clamped({centre[0] + t * (simplex[worst][0] - centre[0]), centre[1] + t * (simplex[worst][1] - centre[1])}); };
    const std::array<double, 2> reflected = along(-1);
    const double fr = cost(reflected);
    if (fr < value[best]) {
      const std::array<double, 2> expanded = along(-2);
      const double fe = cost(expanded);
      if (fe < fr) simplex[worst] = expanded, value[worst] = fe;
      else simplex[worst] = reflected, value[worst] = fr;
    } else if (fr < value[mid]) {
      simplex[worst] = reflected, value[worst] = fr;
    } else {
      const std::array<double, 2> contracted = along(0.5);
      const double fc = cost(contracted);
      if (fc < value[worst]) {
        simplex[worst] = contracted, value[worst] = fc;
      } else {  // shrink toward the best
        for (int k : {mid, worst}) {
          simplex[k] = {(simplex[k][0] + simplex[best][0]) / 2, (simplex[k][1] + simplex[best][1]) / 2};
          value[k] = cost(simplex[k]);
        }
      }
    }
  }
  const int best = static_cast<int>(std::min_element(value.begin(), value.end()) - value.begin());
  GgxFit fit;
  fit.alpha_x = std::exp(simplex[best][0]), fit.alpha_y = std::exp(simplex[best][1]);
  std::tie(fit.rel_rmse, fit.scale) = misfit(samples, fit.alpha_x, fit.alpha_y, unit_scale);
  fit.identity_rel_rmse = misfit(samples, std::clamp(ward.alpha_x, kMinAlpha, kMaxAlpha), std::clamp(ward.alpha_y, kMinAlpha, kMaxAlpha), unit_scale).first;
  return fit;
}

double WardGgxTable::node_alpha(long index) { return std::exp(static_cast<double>(index) * kGridStep); }

GgxFit WardGgxTable::node(long x, long y, bool unit_scale) {
  const std::tuple<long, long, bool> key{x, y, unit_scale};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = fits_.find(key); it != fits_.end()) return it->second;
  }
  const GgxFit fit = fit_ggx_to_ward(WardLobe{node_alpha(x), node_alpha(y), variant_}, unit_scale);
  std::lock_guard<std::mutex> lock(mutex_);
  return fits_.emplace(key, fit).first->second;
}

GgxFit WardGgxTable::operator()(double alpha_x, double alpha_y, bool unit_scale) {
  const double fx = clamp_log_alpha(std::log(alpha_x)) / kGridStep, fy = clamp_log_alpha(std::log(alpha_y)) / kGridStep;
  const long x0 = static_cast<long>(std::floor(fx)), y0 = static_cast<long>(std::floor(fy));
  const double tx = fx - static_cast<double>(x0), ty = fy - static_cast<double>(y0);
  GgxFit out;
  out.alpha_x = out.alpha_y = out.scale = 0;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const double w = (i ? tx : 1 - tx) * (j ? ty : 1 - ty);
      if (w == 0) continue;
      const GgxFit n = node(x0 + i, y0 + j, unit_scale);
      out.alpha_x += w * std::log(n.alpha_x), out.alpha_y += w * std::log(n.alpha_y), out.scale += w * n.scale;
      out.rel_rmse += w * n.rel_rmse, out.identity_rel_rmse += w * n.identity_rel_rmse;
    }
  out.alpha_x = std::exp(out.alpha_x), out.alpha_y = std::exp(out.alpha_y);
  return out;
}

std::size_t WardGgxTable::fits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return fits_.size();
}

}  // namespace spax
