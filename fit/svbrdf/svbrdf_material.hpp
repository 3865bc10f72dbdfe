// A fitted SVBRDF as a Material: the height raster as the heightfield, per-band kd and ks made
// spectra on a wavelength grid by the spectral reconstruction (from the device's bands: light
// SPD × filter × QE), the fitted normal and φ expressed in the heightfield's surface frame, and
// the fit's residual, iteration and flag maps.
#pragma once
#include "fit/geometry/height_from_points.hpp"
#include "fit/samples/sample_store.hpp"
#include "fit/svbrdf/svbrdf_fit.hpp"
#include "render/device/capture.hpp"
#include "render/material/material.hpp"

namespace spax {

// One row per store band on `grid` (any scale; the reconstruction normalises rows).
Eigen::MatrixXd band_sensitivities(const Capture& capture, const std::vector<SampleBand>& bands, const WavelengthGrid& grid);

// Texels never fitted (unseen, no cluster) take the nearest fitted texel's parameters and keep
// their flag; texels flagged kTexelOutside are black (kd = ks = 0, the raster's normal) and
// are not sources of that fill. Texels whose fit agrees with no neighbour
// (fit/svbrdf/spatial_outliers.hpp) are flagged kTexelSpatialOutlier and keep their values, unless
// `fill_outliers` fills them the same way from the nearest texel that is not one (on the demo's
// tile that made renders further from the truth: the texels found were fine relief, not errors).
// InputError if no texel was fitted at all.
// `sensitivities`: one row per band on `grid` (band_sensitivities for a capture).
Material svbrdf_material(const SvbrdfFitResult& fit, const HeightRaster& raster, const Eigen::MatrixXd& sensitivities, const WardFitSettings& model,
                         const WavelengthGrid& grid, bool fill_outliers = false);

}  // namespace spax
