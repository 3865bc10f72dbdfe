#include "spectral/cct.hpp"

#include <cmath>

#include "spectral/color_spaces.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"

namespace spax {
namespace {

Eigen::Vector2d planckian_uv(double temperature) {
  const Observer& o = Observer::cie1931();
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < o.xbar.size(); ++k) {
    const double p = planck_radiance(o.xbar.wavelength(k), temperature);
    xyz += p * Eigen::Vector3d(o.xbar[k], o.ybar[k], o.zbar[k]);
  }
  return xyz_to_uv1960(xyz);
}

double distance_at_mired(const Eigen::Vector2d& uv, double mired) { return (planckian_uv(1e6 / mired) - uv).norm(); }

}  // namespace

ColorTemperature correlated_color_temperature(const Eigen::Vector2d& xy) {
  const Eigen::Vector2d uv = xyz_to_uv1960(xy_to_xyz(xy));
  // Coarse scan in mireds (10..1000, i.e. 100000 K..1000 K), then golden-section refinement.
  double best = 10.0, best_d = distance_at_mired(uv, best);
  for (double m = 10.0; m <= 1000.0; m += 5.0) {
    const double d = distance_at_mired(uv, m);
    if (d < best_d) best_d = d, best = m;
  }
  double lo = std::max(10.0, best - 5.0), hi = std::min(1000.0, best + 5.0);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
  double fa = distance_at_mired(uv, a), fb = distance_at_mired(uv, b);
  for (int i = 0; i < 60; ++i) {
    if (fa < fb) hi = b, b = a, fb = fa, a = hi - phi * (hi - lo), fa = distance_at_mired(uv, a);
    else lo = a, a = b, fa = fb, b = lo + phi * (hi - lo), fb = distance_at_mired(uv, b);
  }
  const double mired = 0.5 * (lo + hi);
  const double cct = 1e6 / mired;
  // Sign of Duv: above the locus (larger v) is positive.
  const Eigen::Vector2d on_locus = planckian_uv(cct);
  const Eigen::Vector2d tangent = planckian_uv(1e6 / (mired + 1e-3)) - planckian_uv(1e6 / (mired - 1e-3));
  const Eigen::Vector2d offset = uv - on_locus;
  const double side = tangent.x() * offset.y() - tangent.y() * offset.x();
  return {cct, std::copysign(offset.norm(), side)};
}

}  // namespace spax
