// SampledSpectrum and SpectralTable: spectra as measured, at increasing but possibly irregular
// wavelengths, before they are resampled onto a WavelengthGrid.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "spectral/spectrum.hpp"

namespace spax {

struct SampledSpectrum {
  std::string name;
  std::vector<double> wavelengths;  // nm, strictly increasing
  std::vector<double> values;

  double at(double wavelength, Extrapolation extrapolation) const {
    return interpolate_linear(wavelengths, values, wavelength, extrapolation);
  }
  Spectrum resampled(const WavelengthGrid& grid, Extrapolation extrapolation) const;
  SampledSpectrum scaled(double factor) const;
};

// Several spectra sharing one wavelength column, as in a CSV or CGATS file.
struct SpectralTable {
  std::vector<double> wavelengths;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[i][k] is names[i] at wavelengths[k]

  std::size_t size() const { return names.size(); }
  SampledSpectrum spectrum(std::size_t i) const { return {names[i], wavelengths, columns[i]}; }
  // The column called `name`; throws InputError listing the names there are.
  SampledSpectrum spectrum(const std::string& name) const;
};

}  // namespace spax
