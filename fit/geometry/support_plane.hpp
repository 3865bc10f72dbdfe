// Where the support an object stands on (a turntable's top) lies in a cloud: a plane through the
// densest layer near z = 0. A turntable's top is a plane every step sees around the object, so
// once the axis is known it is the one flat crowd of points near the holder plane; without
// markers in view it also says where the holder plane is, which nothing else does.
#pragma once
#include <vector>

#include "fit/geometry/triangulation.hpp"

namespace spax {

struct SupportPlane {
  double slope_x = 0, slope_y = 0, height = 0;  // z = slope_x · x + slope_y · y + height
  std::size_t points = 0;                        // the points it was fitted to (0: none found)
  double above(const Eigen::Vector3d& p) const { return p.z() - slope_x * p.x() - slope_y * p.y() - height; }
};

// The `window_mm` layer holding the most points within `search_mm` of z = 0, then the plane fitted
// to it by least squares, refitted twice to the points within half the window of it (a coarse
// projector spreads a plane's points evenly over a stripe's depth, so no single level stands
// out). Nothing found when the layer holds fewer than `min_points`.
SupportPlane find_support_plane(const std::vector<SurfacePoint>& points, double search_mm = 10, double window_mm = 2, std::size_t min_points = 100);

}  // namespace spax
