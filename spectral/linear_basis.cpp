#include "spectral/linear_basis.hpp"

#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "spectral/colorimetry.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"
#include "spectral/rgb_space.hpp"

namespace spax {

Eigen::MatrixXd smooth_rgb_basis(const ReflectanceToRgb& to_rgb) {
  const auto n = static_cast<Eigen::Index>(to_rgb.grid.count);
  Eigen::MatrixXd m(3, n);
  for (Eigen::Index k = 0; k < n; ++k) m(0, k) = to_rgb.r[k], m(1, k) = to_rgb.g[k], m(2, k) = to_rgb.b[k];
  // min ‖D b‖² subject to M b = e_j: b = H⁻¹ Mᵀ (M H⁻¹ Mᵀ)⁻¹, H = DᵀD + a little identity.
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(n - 2, 0), n);
  for (Eigen::Index k = 0; k + 2 < n; ++k) d(k, k) = 1, d(k, k + 1) = -2, d(k, k + 2) = 1;
  const Eigen::MatrixXd h = d.transpose() * d + 1e-6 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::LDLT<Eigen::MatrixXd> factor(h);
  const Eigen::MatrixXd hm = factor.solve(m.transpose());
  return hm * (m * hm).inverse();
}

Eigen::MatrixXd srgb_channel_basis(const WavelengthGrid& grid) {
  const auto weights = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), grid);
  return smooth_rgb_basis(ReflectanceToRgb::make(RgbSpace::by_name("srgb"), weights));
}

Eigen::MatrixXd hat_basis(const std::vector<double>& w, const WavelengthGrid& grid) {
  if (w.empty()) throw std::invalid_argument("hat_basis: no wavelengths");
  for (std::size_t i = 1; i < w.size(); ++i)
    if (!(w[i] > w[i - 1])) throw std::invalid_argument("hat_basis: wavelengths must ascend");
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(grid.count), static_cast<Eigen::Index>(w.size()));
  for (std::size_t k = 0; k < grid.count; ++k) {
    const double x = grid[k];
    const auto K = static_cast<Eigen::Index>(k);
    if (x <= w.front()) b(K, 0) = 1;
    else if (x >= w.back()) b(K, static_cast<Eigen::Index>(w.size() - 1)) = 1;
    else
      for (std::size_t i = 0; i + 1 < w.size(); ++i)
        if (x >= w[i] && x <= w[i + 1]) {
          const double t = (x - w[i]) / (w[i + 1] - w[i]);
          b(K, static_cast<Eigen::Index>(i)) = 1 - t, b(K, static_cast<Eigen::Index>(i + 1)) = t;
          break;
        }
  }
  return b;
}

}  // namespace spax
