// The convex hull of points in a plane (Andrew's monotone chain, 1979): a chart's smallest
// bounding rectangle, an object's footprint on the plane it stands on.
#pragma once
#include <vector>

#include <Eigen/Core>

namespace spax {

// Counter-clockwise, without repeated or collinear points; fewer than three points come back
// as they are (sorted).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points);

// Whether q lies inside or on a counter-clockwise convex polygon.
bool inside_convex(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& q);

}  // namespace spax
