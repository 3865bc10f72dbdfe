// A reconstructed height raster against a known heightfield (the virtual scanner's truth): height
// RMSE and normal error where the raster is confident and the truth not steep.
#pragma once
#include <cstddef>

#include "fit/geometry/height_from_points.hpp"
#include "render/surface/heightfield.hpp"

namespace spax {

struct HeightComparison {
  double rmse_mm = 0, median_abs_mm = 0;
  double median_normal_deg = 0;  // against the truth resampled onto the raster, same estimator
  std::size_t cells = 0;
};

// The truth is centred on the turntable axis like the raster. Cells count when their confidence
// is ≥ 0.5, they lie 2 truth samples inside its border, and the truth's slope there is ≤
// `steep_slope` (edges of a relief, where one cell straddles two heights). Normals use
// raster_normals(·, radius) on both, so the comparison is of the reconstruction, not of how much
// texture a raster of this pitch can hold.
HeightComparison compare_heights(const HeightRaster& raster, const Heightfield& truth, int radius = 2, double steep_slope = 0.5);

}  // namespace spax
