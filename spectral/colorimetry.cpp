#include "spectral/colorimetry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "spectral/color_spaces.hpp"
#include "spectral/error.hpp"

namespace spax {

TristimulusWeights TristimulusWeights::for_reflectance(const Observer& observer, const SampledSpectrum& illuminant,
                                                       const WavelengthGrid& grid) {
  TristimulusWeights w{grid, std::vector<double>(grid.count), std::vector<double>(grid.count),
                       std::vector<double>(grid.count), Eigen::Vector3d::Zero()};
  double y_sum = 0;
  for (std::size_t k = 0; k < grid.count; ++k) {
    const double lambda = grid[k];
    const double s = illuminant.at(lambda, Extrapolation::Zero) * grid.step;
    w.x[k] = s * observer.xbar.at(lambda, Extrapolation::Zero);
    w.y[k] = s * observer.ybar.at(lambda, Extrapolation::Zero);
    w.z[k] = s * observer.zbar.at(lambda, Extrapolation::Zero);
    y_sum += w.y[k];
  }
  if (!(y_sum > 0))
    throw InputError("illuminant '" + illuminant.name + "' has no power over " + grid.to_string() + " nm");
  const double k = 100.0 / y_sum;
  for (std::size_t i = 0; i < grid.count; ++i) {
    w.x[i] *= k;
    w.y[i] *= k;
    w.z[i] *= k;
    w.white += Eigen::Vector3d(w.x[i], w.y[i], w.z[i]);
  }
  return w;
}

Eigen::Vector3d TristimulusWeights::xyz(std::span<const double> r) const {
  if (r.size() != grid.count)
    throw std::invalid_argument("reflectance has " + std::to_string(r.size()) + " values, grid " + grid.to_string() +
                                " has " + std::to_string(grid.count));
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < grid.count; ++k) out += r[k] * Eigen::Vector3d(x[k], y[k], z[k]);
  return out;
}

Eigen::Vector3d TristimulusWeights::xyz(const SampledSpectrum& reflectance) const {
  return xyz(reflectance.resampled(grid, Extrapolation::Clamp).values());
}

Eigen::Vector3d emission_xyz(const Observer& observer, const SampledSpectrum& spd, const WavelengthGrid& grid) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < grid.count; ++k) {
    const double lambda = grid[k];
    const double s = spd.at(lambda, Extrapolation::Zero) * grid.step;
    out += s * Eigen::Vector3d(observer.xbar.at(lambda, Extrapolation::Zero), observer.ybar.at(lambda, Extrapolation::Zero),
                               observer.zbar.at(lambda, Extrapolation::Zero));
  }
  return out;
}

void reflectances_to_lab(const TristimulusWeights& weights, std::span<const float> spectra, std::span<float> lab) {
  const std::size_t bands = weights.grid.count;
  const std::size_t count = spectra.size() / bands;
  if (spectra.size() != count * bands || lab.size() != 3 * count)
    throw std::invalid_argument("reflectances_to_lab: buffer sizes do not match the grid");
  // Weights pre-divided by the white, so the sums are X/Xn, Y/Yn, Z/Zn directly.
  std::vector<float> wx(bands), wy(bands), wz(bands);
  for (std::size_t k = 0; k < bands; ++k) {
    wx[k] = static_cast<float>(weights.x[k] / weights.white.x());
    wy[k] = static_cast<float>(weights.y[k] / weights.white.y());
    wz[k] = static_cast<float>(weights.z[k] / weights.white.z());
  }
  for (std::size_t i = 0; i < count; ++i) {
    const float* r = spectra.data() + i * bands;
    float sx = 0, sy = 0, sz = 0;
    for (std::size_t k = 0; k < bands; ++k) {
      sx += wx[k] * r[k];
      sy += wy[k] * r[k];
      sz += wz[k] * r[k];
    }
    const float fx = lab_f(sx), fy = lab_f(sy), fz = lab_f(sz);
    lab[3 * i + 0] = 116.0f * fy - 16.0f;
    lab[3 * i + 1] = 500.0f * (fx - fy);
    lab[3 * i + 2] = 200.0f * (fy - fz);
  }
}

}  // namespace spax
