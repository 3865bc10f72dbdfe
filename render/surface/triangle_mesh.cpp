#include "render/surface/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/Geometry>

#include "spectral/error.hpp"

namespace spax {

TriangleMesh::Box TriangleMesh::bounds() const {
  Box box{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
  for (const Eigen::Vector3f& p : positions) {
    box.low = box.low.cwiseMin(p.cast<double>());
    box.high = box.high.cwiseMax(p.cast<double>());
  }
  return box;
}

double TriangleMesh::face_area(std::size_t f) const {
  const auto& t = faces[f];
  const Vec3 a = positions[t[0]].cast<double>(), b = positions[t[1]].cast<double>(), c = positions[t[2]].cast<double>();
  return 0.5 * (b - a).cross(c - a).norm();
}

double TriangleMesh::surface_area() const {
  double sum = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) sum += face_area(f);
  return sum;
}

void validate_mesh(const TriangleMesh& mesh, const std::string& source, std::size_t regions) {
  const std::size_t n = mesh.positions.size();
  if (mesh.faces.empty()) throw InputError(source + ": the mesh has no faces");
  for (std::size_t v = 0; v < n; ++v)
    if (!mesh.positions[v].allFinite()) throw InputError(source + ": vertex " + std::to_string(v) + " has a non-finite position");
  auto check_per_vertex = [&](std::size_t size, const char* what) {
    if (size != 0 && size != n)
      throw InputError(source + ": " + std::to_string(size) + " " + what + " for " + std::to_string(n) + " vertices");
  };
  check_per_vertex(mesh.normals.size(), "normals");
  check_per_vertex(mesh.tangents.size(), "tangents");
  check_per_vertex(mesh.uvs.size(), "UVs");
  for (std::size_t v = 0; v < mesh.normals.size(); ++v)
    if (!mesh.normals[v].allFinite() || std::abs(mesh.normals[v].norm() - 1) > 1e-3)
      throw InputError(source + ": vertex " + std::to_string(v) + " has a normal that is not a finite unit vector");
  for (std::size_t v = 0; v < mesh.uvs.size(); ++v)
    if (!mesh.uvs[v].allFinite()) throw InputError(source + ": vertex " + std::to_string(v) + " has a non-finite UV");
  if (!mesh.face_region.empty() && mesh.face_region.size() != mesh.faces.size())
    throw InputError(source + ": " + std::to_string(mesh.face_region.size()) + " face regions for " + std::to_string(mesh.faces.size()) + " faces");
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (std::uint32_t i : mesh.faces[f])
      if (i >= n)
        throw InputError(source + ": face " + std::to_string(f) + " uses vertex " + std::to_string(i) + " of " + std::to_string(n));
  const TriangleMesh::Box box = mesh.bounds();
  const double diagonal2 = (box.high - box.low).squaredNorm();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& t = mesh.faces[f];
    if (degenerate_face(mesh, f, diagonal2))
      throw InputError(source + ": face " + std::to_string(f) + " (vertices " + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                       std::to_string(t[2]) + ") is degenerate: its area is zero");
    if (regions && !mesh.face_region.empty() && mesh.face_region[f] >= regions)
      throw InputError(source + ": face " + std::to_string(f) + " is in region " + std::to_string(mesh.face_region[f]) + " of " + std::to_string(regions));
  }
}

bool degenerate_face(const TriangleMesh& mesh, std::size_t f, double diagonal2) {
  const auto& t = mesh.faces[f];
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || !(mesh.face_area(f) > 1e-12 * diagonal2);
}

bool closed_surface(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, std::uint32_t> edges;
  for (const auto& t : mesh.faces)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = t[k], b = t[(k + 1) % 3];
      ++edges[std::min(a, b) << 32 | std::max(a, b)];
    }
  for (const auto& [edge, faces] : edges)
    if (faces != 2) return false;
  return !edges.empty();
}

void compute_vertex_normals(TriangleMesh& mesh) {
  std::vector<Vec3> sum(mesh.positions.size(), Vec3::Zero());
  for (const auto& t : mesh.faces) {
    const Vec3 a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(), c = mesh.positions[t[2]].cast<double>();
    const Vec3 n = (b - a).cross(c - a);  // its length is twice the area: area-weighted
    for (std::uint32_t i : t) sum[i] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < sum.size(); ++v)
    mesh.normals[v] = sum[v].squaredNorm() > 0 ? Eigen::Vector3f(sum[v].normalized().cast<float>()) : Eigen::Vector3f::UnitZ();
}

}  // namespace spax
