// RGB → smooth, bounded reflectance by the sigmoid-polynomial model of Jakob & Hanika,
// "A Low-Dimensional Function Space for Efficient Spectral Upsampling" (CGF 38(2), 2019).
#pragma once
#include <Eigen/Core>

#include "spectral/reflectance_rgb.hpp"
#include "spectral/spectrum.hpp"

namespace spax {

// ρ(λ) = S(c0 t² + c1 t + c2), t = (λ − 580 nm) / 200 nm, S(x) = ½ + x / (2√(1 + x²)):
// smooth, strictly inside (0, 1) for every coefficient triple.
struct SigmoidPolynomial {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();

  static double sigmoid(double x) { return 0.5 + x / (2.0 * std::sqrt(1.0 + x * x)); }
  static double t_of(double wavelength) { return (wavelength - 580.0) / 200.0; }
  double operator()(double wavelength) const {
    const double t = t_of(wavelength);
    return sigmoid((c[0] * t + c[1]) * t + c[2]);
  }
  Spectrum to_spectrum(const WavelengthGrid& grid) const;
};

struct UpsamplingFit {
  SigmoidPolynomial spectrum;
  Eigen::Vector3d rgb_reached;  // rgb of the fitted spectrum
  double residual;              // max |rgb_reached − target|
};

// Fits one colour at a time (no lookup table): Levenberg–Marquardt on the three coefficients,
// with continuation from mid grey toward the target so saturated colours converge.
class RgbUpsampler {
public:
  explicit RgbUpsampler(ReflectanceToRgb to_rgb) : to_rgb_(std::move(to_rgb)) {}
  // target: linear RGB of the space to_rgb was built for, each component in [0, 1].
  UpsamplingFit fit(const Eigen::Vector3d& target) const;
  const ReflectanceToRgb& to_rgb() const { return to_rgb_; }

private:
  bool solve(const Eigen::Vector3d& target, Eigen::Vector3d& c, double tolerance) const;
  ReflectanceToRgb to_rgb_;
};

}  // namespace spax
