// A cloud in cubes of a fixed size, for the points near a query: the nearest one, or all within
// a radius (completeness against a truth, normals from neighbourhoods).
#pragma once
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace spax {

class PointGrid {
public:
  // Keeps a reference to `points`, which must outlive the grid.
  PointGrid(const std::vector<Eigen::Vector3d>& points, double cell_mm);
  // Distance to the nearest point, searching out to `cap` (returns `cap` beyond it).
  double nearest(const Eigen::Vector3d& q, double cap) const;
  // Calls f(index) for every point within `radius` of q.
  void within(const Eigen::Vector3d& q, double radius, const std::function<void(std::uint32_t)>& f) const;

private:
  Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const;
  static std::uint64_t key(const Eigen::Vector3i& c);
  const std::vector<Eigen::Vector3d>& points_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace spax
