// Tristimulus integration the CIE 015 way: sums at the integration grid's interval of
// illuminant × reflectance × CMF, normalised so the perfect reflecting diffuser has Y = 100.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "spectral/observer.hpp"
#include "spectral/spectral_table.hpp"

namespace spax {

// Weights w_x, w_y, w_z on a grid with XYZ(r) = Σ_k w(λ_k) r(λ_k): k S(λ) x̄(λ) Δλ with
// k = 100 / Σ S ȳ Δλ. The illuminant is zero outside its table (so the sums stop where it
// stops); the CMFs are zero outside 360..830 nm.
struct TristimulusWeights {
  WavelengthGrid grid;
  std::vector<double> x, y, z;
  Eigen::Vector3d white;  // XYZ of the perfect reflecting diffuser: (Xn, 100, Zn)

  static TristimulusWeights for_reflectance(const Observer& observer, const SampledSpectrum& illuminant,
                                            const WavelengthGrid& grid = kDefaultIntegrationGrid);

  // XYZ of a reflectance given on exactly this grid.
  Eigen::Vector3d xyz(std::span<const double> reflectance) const;
  // XYZ of a measured reflectance; outside its range its end values are repeated (CIE 015).
  Eigen::Vector3d xyz(const SampledSpectrum& reflectance) const;
};

// Unnormalised XYZ of an emission spectrum, Σ S x̄ Δλ on the grid (for chromaticity and CCT).
Eigen::Vector3d emission_xyz(const Observer& observer, const SampledSpectrum& spd,
                             const WavelengthGrid& grid = kDefaultIntegrationGrid);

// Batched reflectance → L*a*b* for many spectra on weights.grid (spectra row-major,
// count × grid.count floats); the white of the weights is the reference white.
void reflectances_to_lab(const TristimulusWeights& weights, std::span<const float> spectra, std::span<float> lab);

}  // namespace spax
