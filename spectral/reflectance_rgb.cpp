#include "spectral/reflectance_rgb.hpp"

#include <stdexcept>

namespace spax {

ReflectanceToRgb ReflectanceToRgb::make(const RgbSpace& space, const TristimulusWeights& weights) {
  const std::size_t n = weights.grid.count;
  ReflectanceToRgb out{weights.grid, std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  Eigen::Vector3d white_rgb = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d w = space.from_xyz * Eigen::Vector3d(weights.x[k], weights.y[k], weights.z[k]);
    out.r[k] = w.x(), out.g[k] = w.y(), out.b[k] = w.z();
    white_rgb += w;
  }
  for (std::size_t k = 0; k < n; ++k) {
    out.r[k] /= white_rgb.x();
    out.g[k] /= white_rgb.y();
    out.b[k] /= white_rgb.z();
  }
  return out;
}

Eigen::Vector3d ReflectanceToRgb::rgb(std::span<const double> rho) const {
  if (rho.size() != grid.count) throw std::invalid_argument("ReflectanceToRgb: reflectance not on the weights' grid");
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < grid.count; ++k) out += rho[k] * Eigen::Vector3d(r[k], g[k], b[k]);
  return out;
}

}  // namespace spax
