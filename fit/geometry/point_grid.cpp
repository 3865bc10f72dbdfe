#include "fit/geometry/point_grid.hpp"

#include <algorithm>
#include <cmath>

namespace spax {

PointGrid::PointGrid(const std::vector<Eigen::Vector3d>& points, double cell) : points_(points), cell_(cell) {
  for (std::uint32_t i = 0; i < points.size(); ++i) cells_[key(cell_of(points[i]))].push_back(i);
}

Eigen::Vector3i PointGrid::cell_of(const Eigen::Vector3d& p) const {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)), static_cast<int>(std::floor(p.z() / cell_)));
}

std::uint64_t PointGrid::key(const Eigen::Vector3i& c) {  // 21 bits per axis
  return (static_cast<std::uint64_t>(c.x() & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(c.y() & 0x1FFFFF) << 21) | static_cast<std::uint64_t>(c.z() & 0x1FFFFF);
}

double PointGrid::nearest(const Eigen::Vector3d& q, double cap) const {
  const Eigen::Vector3i c = cell_of(q);
  const int reach = static_cast<int>(std::ceil(cap / cell_));
  double best = cap;
  for (int r = 0; r <= reach; ++r) {
    // Cubes at Chebyshev distance r from q's: any point in them is at least (r − 1) cells away.
    if (r > 0 && (r - 1) * cell_ >= best) break;
    for (int dz = -r; dz <= r; ++dz)
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (std::uint32_t i : it->second) best = std::min(best, (points_[i] - q).norm());
        }
  }
  return best;
}

void PointGrid::within(const Eigen::Vector3d& q, double radius, const std::function<void(std::uint32_t)>& f) const {
  const Eigen::Vector3i lo = cell_of(q - Eigen::Vector3d::Constant(radius)), hi = cell_of(q + Eigen::Vector3d::Constant(radius));
  const double r2 = radius * radius;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const auto it = cells_.find(key({x, y, z}));
        if (it == cells_.end()) continue;
        for (std::uint32_t i : it->second)
          if ((points_[i] - q).squaredNorm() <= r2) f(i);
      }
}

}  // namespace spax
