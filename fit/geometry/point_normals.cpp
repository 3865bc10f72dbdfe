#include "fit/geometry/point_normals.hpp"

#include <optional>
#include <utility>

#include <Eigen/Eigenvalues>

#include "fit/geometry/point_grid.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

// The plane through the points within `radius` of q: their mean and the covariance's smallest
// eigenvector. Nothing when fewer than 8 points are there.
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> local_plane(const PointGrid& grid, const std::vector<Eigen::Vector3d>& positions,
                                                                       const Eigen::Vector3d& q, double radius) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  std::size_t count = 0;
  grid.within(q, radius, [&](std::uint32_t j) { mean += positions[j], second += positions[j] * positions[j].transpose(), ++count; });
  if (count < 8) return std::nullopt;
  mean /= static_cast<double>(count);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(second / static_cast<double>(count) - mean * mean.transpose());
  return std::pair{mean, Eigen::Vector3d(eigen.eigenvectors().col(0))};  // the smallest eigenvalue's: across the surface
}

}  // namespace

std::vector<Eigen::Vector3f> cloud_normals(const std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3d>& eyes, const NormalOptions& o) {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(points.size());
  for (const SurfacePoint& p : points) {
    if (p.view >= eyes.size()) throw InputError("cloud normals: a point of view " + std::to_string(p.view) + " but " + std::to_string(eyes.size()) + " cameras");
    positions.push_back(p.position);
  }
  const PointGrid grid(positions, o.radius_mm);
  std::vector<Eigen::Vector3d> raw(points.size());
  parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3d toward = (eyes[points[i].view] - positions[i]).normalized();
      Eigen::Vector3d n = toward;
      for (double r = o.radius_mm; r <= 4 * o.radius_mm; r *= 2)
        if (const auto plane = local_plane(grid, positions, positions[i], r)) {
          n = plane->second;
          break;
        }
      raw[i] = n.dot(toward) < 0 ? Eigen::Vector3d(-n) : n;
    }
  });
  std::vector<Eigen::Vector3f> out(points.size());
  parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      Eigen::Vector3d sum = raw[i];
      if (o.smoothing_mm > 0)
        grid.within(positions[i], o.smoothing_mm, [&](std::uint32_t j) {
          if (j != i && raw[j].dot(raw[i]) > 0) sum += raw[j];  // the same side of a thin wall only
        });
      out[i] = sum.normalized().cast<float>();
    }
  });
  return out;
}

void project_onto_local_planes(std::vector<SurfacePoint>& points, double radius) {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(points.size());
  for (const SurfacePoint& p : points) positions.push_back(p.position);
  const PointGrid grid(positions, radius);
  parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto plane = local_plane(grid, positions, positions[i], radius);
      if (!plane) continue;
      const auto& [mean, n] = *plane;
      points[i].position = positions[i] - (positions[i] - mean).dot(n) * n;
    }
  });
}

}  // namespace spax
