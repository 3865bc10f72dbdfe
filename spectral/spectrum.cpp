#include "spectral/spectrum.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "spectral/spectral_table.hpp"
#include "spectral/error.hpp"

namespace spax {

double interpolate_linear(std::span<const double> x, std::span<const double> y, double xq,
                          Extrapolation extrapolation) {
  const std::size_t n = x.size();
  if (xq <= x[0] || xq >= x[n - 1]) {
    if (xq == x[0]) return y[0];
    if (xq == x[n - 1]) return y[n - 1];
    if (extrapolation == Extrapolation::Zero) return 0.0;
    return xq < x[0] ? y[0] : y[n - 1];
  }
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin());
  const std::size_t lo = hi - 1;
  const double t = (xq - x[lo]) / (x[hi] - x[lo]);
  return y[lo] + t * (y[hi] - y[lo]);
}

Spectrum::Spectrum(WavelengthGrid grid, std::vector<double> values) : grid_(grid), values_(std::move(values)) {
  if (values_.size() != grid_.count)
    throw std::invalid_argument("Spectrum: " + std::to_string(values_.size()) + " values for a grid of " +
                                std::to_string(grid_.count));
}

double Spectrum::at(double wavelength, Extrapolation extrapolation) const {
  const double position = (wavelength - grid_.start) / grid_.step;
  const double last = static_cast<double>(grid_.count - 1);
  if (position < 0 || position > last)
    return extrapolation == Extrapolation::Zero ? 0.0 : (position < 0 ? values_.front() : values_.back());
  if (grid_.count == 1) return values_.front();
  const std::size_t lo = std::min(static_cast<std::size_t>(position), grid_.count - 2);
  const double t = position - static_cast<double>(lo);
  return values_[lo] + t * (values_[lo + 1] - values_[lo]);
}

Spectrum Spectrum::resampled(const WavelengthGrid& grid, Extrapolation extrapolation) const {
  std::vector<double> out(grid.count);
  for (std::size_t i = 0; i < grid.count; ++i) out[i] = at(grid[i], extrapolation);
  return {grid, std::move(out)};
}

double Spectrum::sum() const {
  double total = 0;
  for (double v : values_) total += v;
  return total;
}

void Spectrum::require_same_grid(const Spectrum& other) const {
  if (!(grid_ == other.grid_))
    throw std::invalid_argument("Spectrum arithmetic on different grids " + grid_.to_string() + " and " +
                                other.grid_.to_string() + "; resample one first");
}

Spectrum& Spectrum::operator+=(const Spectrum& o) { require_same_grid(o); for (std::size_t i = 0; i < size(); ++i) values_[i] += o.values_[i]; return *this; }
Spectrum& Spectrum::operator-=(const Spectrum& o) { require_same_grid(o); for (std::size_t i = 0; i < size(); ++i) values_[i] -= o.values_[i]; return *this; }
Spectrum& Spectrum::operator*=(const Spectrum& o) { require_same_grid(o); for (std::size_t i = 0; i < size(); ++i) values_[i] *= o.values_[i]; return *this; }
Spectrum& Spectrum::operator/=(const Spectrum& o) { require_same_grid(o); for (std::size_t i = 0; i < size(); ++i) values_[i] /= o.values_[i]; return *this; }
Spectrum& Spectrum::operator*=(double f) { for (double& v : values_) v *= f; return *this; }

Spectrum SampledSpectrum::resampled(const WavelengthGrid& grid, Extrapolation extrapolation) const {
  std::vector<double> out(grid.count);
  for (std::size_t i = 0; i < grid.count; ++i) out[i] = at(grid[i], extrapolation);
  return {grid, std::move(out)};
}

SampledSpectrum SampledSpectrum::scaled(double factor) const {
  SampledSpectrum copy = *this;
  for (double& v : copy.values) v *= factor;
  return copy;
}

SampledSpectrum SpectralTable::spectrum(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return spectrum(i);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("no spectrum named '" + name + "' (there are: " + known + ")");
}

}  // namespace spax
