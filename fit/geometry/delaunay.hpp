// Delaunay triangulation of scattered points in the plane (Bowyer–Watson, points inserted in a
// spatially coherent order with a walk to locate each), and linear interpolation over it: the
// "Delaunay-linear" gridding that gdal_grid -a linear also does.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace spax {

class DelaunayTriangulation {
public:
  // Duplicate points (closer than 1e-9 of the extent) are kept once. InputError for fewer than 3
  // distinct points or all of them on one line.
  explicit DelaunayTriangulation(std::vector<Eigen::Vector2d> points);

  // Triangles as indices into the input points, counter-clockwise.
  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return triangles_; }

  // Index of a triangle containing p (walking from `hint`), or −1 outside the convex hull.
  long locate(const Eigen::Vector2d& p, long hint = 0) const;

  // Barycentric weights of p in triangle t.
  Eigen::Vector3d barycentric(long t, const Eigen::Vector2d& p) const;

private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<std::array<std::int32_t, 3>> neighbours_;  // across the edge opposite vertex k, −1 on the hull
};

}  // namespace spax
