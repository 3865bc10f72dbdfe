// Spectrum: values on a WavelengthGrid, with linear resampling and element-wise arithmetic.
// Used for reflectances, SPDs, CMFs and band sensitivities alike.
#pragma once
#include <span>
#include <vector>

#include "spectral/wavelength_grid.hpp"

namespace spax {

// What a spectrum is taken to be outside the wavelengths it was given at.
// Clamp repeats the end values (CIE 015's advice for reflectances measured over a short range);
// Zero makes it vanish (an SPD emits nothing where it is not given, which restricts the sums
// to its range, as the CIE does for tables that stop at 780 nm).
enum class Extrapolation { Clamp, Zero };

// Piecewise-linear interpolation of (x, y) at xq; x strictly increasing, at least one point.
double interpolate_linear(std::span<const double> x, std::span<const double> y, double xq,
                          Extrapolation extrapolation);

class Spectrum {
public:
  Spectrum() = default;
  Spectrum(WavelengthGrid grid, double value) : grid_(grid), values_(grid.count, value) {}
  Spectrum(WavelengthGrid grid, std::vector<double> values);

  const WavelengthGrid& grid() const { return grid_; }
  std::size_t size() const { return values_.size(); }
  double operator[](std::size_t i) const { return values_[i]; }
  double& operator[](std::size_t i) { return values_[i]; }
  std::span<const double> values() const { return values_; }
  double wavelength(std::size_t i) const { return grid_[i]; }

  double at(double wavelength, Extrapolation extrapolation) const;
  // Point evaluation of the linear interpolant at the new grid's wavelengths (not band
  // averaging): exact for the CIE's 5 nm tables, which are subsamples of the 1 nm ones.
  Spectrum resampled(const WavelengthGrid& grid, Extrapolation extrapolation) const;
  double sum() const;

  Spectrum& operator+=(const Spectrum& other);
  Spectrum& operator-=(const Spectrum& other);
  Spectrum& operator*=(const Spectrum& other);
  Spectrum& operator/=(const Spectrum& other);
  Spectrum& operator*=(double factor);

private:
  void require_same_grid(const Spectrum& other) const;
  WavelengthGrid grid_;
  std::vector<double> values_;
};

inline Spectrum operator+(Spectrum a, const Spectrum& b) { return a += b; }
inline Spectrum operator-(Spectrum a, const Spectrum& b) { return a -= b; }
inline Spectrum operator*(Spectrum a, const Spectrum& b) { return a *= b; }
inline Spectrum operator/(Spectrum a, const Spectrum& b) { return a /= b; }
inline Spectrum operator*(Spectrum a, double f) { return a *= f; }
inline Spectrum operator*(double f, Spectrum a) { return a *= f; }

}  // namespace spax
