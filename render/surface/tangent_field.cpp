#include "render/surface/tangent_field.hpp"

#include <algorithm>

namespace spax {

void tangents_around_axis(TriangleMesh& mesh, const Vec3& axis, const Vec3& reference) {
  if (mesh.normals.size() != mesh.positions.size()) compute_vertex_normals(mesh);
  const Vec3 a = axis.normalized();
  auto radial = [&](std::size_t v) {
    const Vec3 p = mesh.positions[v].cast<double>();
    return Vec3(p - p.dot(a) * a);
  };
  double radius = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) radius = std::max(radius, radial(v).norm());
  const double near_axis = 0.02 * radius;
  constexpr double kAlong = 0.3;  // the circumference's projection below which the axis takes over
  auto onto_plane = [](const Vec3& w, const Vec3& n) { return Vec3(w - w.dot(n) * n); };
  mesh.tangents.resize(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3 n = mesh.normals[v].cast<double>().normalized();
    const Vec3 r = radial(v);
    const double off_axis = std::clamp(r.norm() / std::max(near_axis, 1e-12), 0.0, 1.0);
    Vec3 around = r.norm() > 0 ? Vec3(a.cross(r).normalized()) : Vec3::Zero();
    around = off_axis * around + (1 - off_axis) * reference.normalized();
    Vec3 t = onto_plane(around, n);
    const double along = t.norm() / std::max(around.norm(), 1e-12);
    if (along < kAlong) t += (1 - along / kAlong) * onto_plane(a, n);
    mesh.tangents[v] = (t.norm() > 1e-9 ? Vec3(t.normalized()) : Vec3(n.unitOrthogonal())).cast<float>();
  }
}

}  // namespace spax
