// Points → a height raster in millimetres on the holder plane: Delaunay-linear interpolation of
// the scattered (x, y, z), holes filled from their nearest measured cell and flagged.
#pragma once
#include <vector>

#include <Eigen/Core>

namespace spax {

struct HeightRaster {
  std::size_t width = 0, height = 0;
  double pitch_mm = 0;
  double origin_x_mm = 0, origin_y_mm = 0;  // holder coordinates of cell (0, 0)'s centre
  std::vector<float> height_mm;             // row-major, row 0 at the smallest y
  // 1 where the cell lies in a triangle no longer than 3 point spacings, falling as triangles
  // stretch across gaps, 0 for cells outside the points' hull (filled from the nearest cell).
  std::vector<float> confidence;
};

// A square raster of `extent_mm` centred on the turntable axis at `pitch_mm`. InputError for
// fewer than 3 points, or a pitch or extent that makes no raster.
HeightRaster grid_heights(const std::vector<Eigen::Vector3d>& points, double pitch_mm, double extent_mm);

// Unit normals per cell (x, y, z interleaved) from the least-squares plane through the
// (2r + 1)² cells around each (clipped at the raster's border). r = 2 by default: on the
// virtual tile at 1 mm it halves the error of r = 1 (0.78° against 1.95°), which structured
// light's projector-pixel steps put into neighbouring cells.
std::vector<float> raster_normals(const HeightRaster& raster, int radius = 2);

}  // namespace spax
