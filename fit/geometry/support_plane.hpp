// Where the support an object stands on (a turntable's top) lies in a cloud: the height of the
// densest layer near z = 0. A turntable's top is a plane perpendicular to its axis that every
// step sees around the object, so once the axis is known it is the one flat crowd of points at
// one height; without markers in view it also says where the holder plane is, which nothing
// else does.
#pragma once
#include <vector>

#include "fit/geometry/triangulation.hpp"

namespace spax {

// The median z of the points in the `window_mm` layer that holds the most of them within
// `search_mm` of z = 0; 0 when it holds fewer than `min_points`.
double support_height_mm(const std::vector<SurfacePoint>& points, double search_mm = 10, double window_mm = 2, std::size_t min_points = 100);

}  // namespace spax
