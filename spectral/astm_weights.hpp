// Tristimulus weighting factors for spectra measured at 10 or 20 nm (ASTM E308-15, derived as
// ASTM E2022-11 does): weights W_i at the measurement's own wavelengths such that Σ W_i R(λ_i)
// is the 1 nm CIE sum of S(λ) x̄(λ) R(λ) with R Lagrange-interpolated between the measured
// values (cubic through the four nearest, quadratic in the first and last interval). Summing
// 10 nm data this way is closer to the truth than resampling it to 5 nm first (CIE 015 §7.2).
#pragma once
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spectral/observer.hpp"
#include "spectral/spectral_table.hpp"

namespace spax {

struct MeasuredIntervalWeights {
  std::vector<double> wavelengths;  // start, start + step, ..., end
  std::vector<double> x, y, z;
  Eigen::Vector3d white;  // Σ W: the perfect diffuser's XYZ (Y = 100)
  // XYZ of a reflectance given at exactly `wavelengths`.
  Eigen::Vector3d xyz(std::span<const double> reflectance) const;
};

// E308's tables span 360-830 nm on a grid through 360 nm; `step` is 10 or 20 (any whole nm
// dividing the interval works). The weights are built over that span (a last incomplete interval
// adds S x̄ to the last weight), normalised so Y = 100 for the perfect diffuser, then adjusted to
// [start, end] as E308 does for shorter data: weights outside added to the first and last ones
// (the measured end values extended). With bandpass_correction, ASTM E308's correction for a
// triangular bandpass equal to the interval (Stearns & Stearns 1988: R'_i = (1 + 2α) R_i −
// α (R_i−1 + R_i+1), α = 0.083; (1 + α) R − α R_next at the ends) is folded into the weights, for
// data as measured rather than corrected. InputError if start or end is off that grid.
MeasuredIntervalWeights astm_e308_weights(const Observer& observer, const SampledSpectrum& illuminant, double start, double end, int step,
                                          bool bandpass_correction = false);

// A spectrum table's regular interval in whole nm (0 when irregular or not whole).
int regular_interval_nm(const std::vector<double>& wavelengths);

}  // namespace spax
