#include "fit/geometry/support_plane.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace spax {

SupportPlane find_support_plane(const std::vector<SurfacePoint>& points, double search_mm, double window_mm, std::size_t min_points) {
  // Counts in tenths of the window, then the window holding the most.
  const double bin = window_mm / 10;
  const std::size_t bins = static_cast<std::size_t>(std::ceil(2 * search_mm / bin));
  std::vector<std::size_t> count(bins, 0);
  for (const SurfacePoint& p : points) {
    const double z = p.position.z() + search_mm;
    if (z >= 0 && z < 2 * search_mm) ++count[std::min(bins - 1, static_cast<std::size_t>(z / bin))];
  }
  std::size_t best = 0, best_count = 0;
  for (std::size_t b = 0; b + 10 <= bins; ++b) {
    std::size_t n = 0;
    for (std::size_t k = b; k < b + 10; ++k) n += count[k];
    if (n > best_count) best = b, best_count = n;
  }
  SupportPlane plane;
  if (best_count < min_points) return plane;
  plane.height = static_cast<double>(best) * bin - search_mm + window_mm / 2;
  double reach = window_mm / 2;
  for (int round = 0; round < 3; ++round) {
    // z = a x + b y + c over the points within `reach` of the plane so far.
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    std::size_t n = 0;
    for (const SurfacePoint& p : points)
      if (std::abs(plane.above(p.position)) <= reach) {
        const Eigen::Vector3d row(p.position.x(), p.position.y(), 1);
        m += row * row.transpose(), r += row * p.position.z(), ++n;
      }
    if (n < min_points) break;
    const Eigen::Vector3d s = m.ldlt().solve(r);
    if (!s.allFinite()) break;
    plane.slope_x = s.x(), plane.slope_y = s.y(), plane.height = s.z(), plane.points = n;
  }
  return plane;
}

}  // namespace spax
