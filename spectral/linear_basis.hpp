// Linear spectral bases for data that only has channels: spectra b_j on a grid such that a
// channel vector c stands for the spectrum Σ c_j b_j. RGB: the smoothest three spectra (least
// second difference) whose RGB under the pipeline's illuminant are exactly the unit primaries,
// so any RGB triple comes back unchanged. Wavelength channels: hat functions at the channels'
// wavelengths (linear interpolation between them, constant beyond).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "spectral/reflectance_rgb.hpp"

namespace spax {

Eigen::MatrixXd smooth_rgb_basis(const ReflectanceToRgb& to_rgb);  // grid × 3
// smooth_rgb_basis for sRGB under D65 (CIE 1931): what channels known only as R, G, B stand for.
Eigen::MatrixXd srgb_channel_basis(const WavelengthGrid& grid);
Eigen::MatrixXd hat_basis(const std::vector<double>& wavelengths_nm, const WavelengthGrid& grid);  // grid × channels; ascending wavelengths

}  // namespace spax
