#include "fit/geometry/point_normals.hpp"

#include <optional>
#include <utility>

#include <Eigen/Eigenvalues>

#include "fit/geometry/point_grid.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

// The plane through the points within `radius` of q that `use` accepts: their mean and the
// covariance's smallest eigenvector. Nothing when fewer than 8 points are there.
template <typename Use>
std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> local_plane(const PointGrid& grid, const std::vector<Eigen::Vector3d>& positions,
                                                                       const Eigen::Vector3d& q, double radius, const Use& use) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  std::size_t count = 0;
  grid.within(q, radius, [&](std::uint32_t j) {
    if (use(j)) mean += positions[j], second += positions[j] * positions[j].transpose(), ++count;
  });
  if (count < 8) return std::nullopt;
  mean /= static_cast<double>(count);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(second / static_cast<double>(count) - mean * mean.transpose());
  return std::pair{mean, Eigen::Vector3d(eigen.eigenvectors().col(0))};  // the smallest eigenvalue's: across the surface
}

// Each point's plane, from the neighbours on its own side of the surface: a thin wall's two
// sides (a vase's lip) lie within one neighbourhood, and a plane through both is neither. The
// side is the cameras': a neighbour counts when the camera that saw it is on the same side of the
// point's plane as the point's own camera. The plane is fitted to all neighbours first, then
// refitted twice to those on its side; its normal is turned toward the point's camera.
struct SidedPlanes {
  std::vector<Eigen::Vector3d> mean, normal;
  std::vector<char> fitted;
};
SidedPlanes sided_planes(const std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3d>& positions, const PointGrid& grid,
                         const std::vector<Eigen::Vector3d>& eyes, double radius_mm, int doublings) {
  SidedPlanes out{std::vector<Eigen::Vector3d>(points.size()), std::vector<Eigen::Vector3d>(points.size()), std::vector<char>(points.size(), 0)};
  parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3d& p = positions[i];
      const Eigen::Vector3d toward = (eyes[points[i].view] - p).normalized();
      out.normal[i] = toward, out.mean[i] = p;
      double r = radius_mm;
      std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> plane;
      for (int d = 0; d <= doublings && !plane; ++d, r *= 2) plane = local_plane(grid, positions, p, r, [](std::uint32_t) { return true; });
      if (!plane) continue;
      r /= 2;
      for (int pass = 0; pass < 2; ++pass) {
        Eigen::Vector3d n = plane->second;
        if (n.dot(toward) < 0) n = -n;
        const auto sided = local_plane(grid, positions, p, r, [&](std::uint32_t j) { return (eyes[points[j].view] - p).dot(n) > 0; });
        if (!sided) break;
        plane = sided;
      }
      out.mean[i] = plane->first, out.normal[i] = plane->second.dot(toward) < 0 ? Eigen::Vector3d(-plane->second) : plane->second;
      out.fitted[i] = 1;
    }
  });
  return out;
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
  const std::vector<Eigen::Vector3d> raw = sided_planes(points, positions, grid, eyes, o.radius_mm, 2).normal;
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

void project_onto_local_planes(std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3d>& eyes, double radius) {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(points.size());
  for (const SurfacePoint& p : points) {
    if (p.view >= eyes.size()) throw InputError("cloud projection: a point of view " + std::to_string(p.view) + " but " + std::to_string(eyes.size()) + " cameras");
    positions.push_back(p.position);
  }
  const PointGrid grid(positions, radius);
  const SidedPlanes planes = sided_planes(points, positions, grid, eyes, radius, 0);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (planes.fitted[i]) points[i].position = positions[i] - (positions[i] - planes.mean[i]).dot(planes.normal[i]) * planes.normal[i];
}

}  // namespace spax
