// A Lambert + Ward material seen at another texel pitch: each new texel is the area average of
// the old texels under its square footprint (a box filter, so detail finer than the new pitch
// is averaged, not aliased), or (Point) the material at the new texel's centre, as a scan that
// samples there sees it: the bilinear height and the nearest old texel. Linear quantities are averaged as they are (heights, kd, ks, F0,
// normals then renormalised); roughness in ln α, which is how the fit and its priors see it;
// the anisotropy axis φ, which is only defined modulo π, as the mean doubled angle. Regions
// take the one covering most of the footprint. Used to judge a scan against a truth sampled
// finer than the scan can resolve, so resolution is not counted as error.
#pragma once
#include "render/material/material.hpp"

namespace spax {

struct TexelRaster {
  std::size_t width = 0, height = 0;
  double pitch_mm = 1;
  // Position of texel (0, 0) relative to the material's centre (the holder frame of a scan).
  double origin_x_mm = 0, origin_y_mm = 0;
  enum class Filter { Box, Point } filter = Filter::Box;
};

// InputError unless the material's primary representation is an SvbrdfWard.
Material resample_svbrdf(const Material& material, const TexelRaster& raster);

}  // namespace spax
