// The dichromatic backend end to end: photometric-stereo normals, the white band's Blinn-Phong
// fit for Ke, every band's kd and Ks at that Ke, spectra by the spectral reconstruction.
#pragma once
#include "fit/geometry/height_from_points.hpp"
#include "fit/samples/sample_store.hpp"
#include "fit/svbrdf/svbrdf_fit.hpp"
#include "render/device/capture.hpp"
#include "render/material/material.hpp"

namespace spax {

// `flags` gets kTexelFitted or kTexelUnseen per texel (unseen texels take the nearest fitted
// texel's values). InputError if no texel could be fitted.
// `sensitivities`: one row per band on `grid`.
Material dichromatic_material(const SampleStore& store, const HeightRaster& raster, const Eigen::MatrixXd& sensitivities, const WavelengthGrid& grid,
                              std::vector<std::uint8_t>& flags);

}  // namespace spax
