// A fitted measured BRDF as a material: one texel's fit repeated over a small flat tile, its
// per-channel kd and ks turned into spectra, so it renders, audits and exports like a scan.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/measured/brdf_fit.hpp"
#include "render/material/material.hpp"
#include "spectral/wavelength_grid.hpp"

namespace spax {

// Spectra of the measurement's channels on `grid` (grid.count × channels): bands at wavelengths
// as hat functions, their end values held beyond them (CIE 015's extension); R, G, B as the
// smoothest spectra with those sRGB (D65) primaries; Y as a flat spectrum.
Eigen::MatrixXd channel_spectra(const std::vector<std::string>& channels, const std::vector<double>& wavelengths, const WavelengthGrid& grid);

// A flat tile of `size` × `size` texels at 1 mm, every texel the fit: svbrdf-ward or
// dichromatic-blinn-phong.
Material brdf_fit_material(const BrdfFit& fit, const Eigen::MatrixXd& spectra, const WavelengthGrid& grid, const std::string& name, std::size_t size = 8);

}  // namespace spax
