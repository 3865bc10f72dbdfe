#include "fit/geometry/poisson_mesh.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "fit/geometry/point_grid.hpp"
#include "fit/geometry/poisson_plugin.h"
#include "render/surface/convex_hull.hpp"
#include "render/surface/mesh_repair.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

struct Plugin {
  SpaxPoissonBuild build = nullptr;
  SpaxPoissonFree release = nullptr;
};

const Plugin& plugin(const std::filesystem::path& path) {
  static std::once_flag once;
  static Plugin p;
  static std::string problem;
  std::call_once(once, [&] {
    void* handle = std::filesystem::exists(path) ? dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL) : nullptr;
    if (!handle) {
      problem = "spax's Open3D plugin " + path.string() + (std::filesystem::exists(path) ? " cannot be loaded: " + std::string(dlerror()) : " was not found");
      return;
    }
    auto version = reinterpret_cast<SpaxPoissonVersion>(dlsym(handle, "spax_poisson_version"));
    p.build = reinterpret_cast<SpaxPoissonBuild>(dlsym(handle, "spax_poisson_build"));
    p.release = reinterpret_cast<SpaxPoissonFree>(dlsym(handle, "spax_poisson_free"));
    if (!version || !p.build || !p.release || version() != SPAX_POISSON_PLUGIN_VERSION) p = {}, problem = path.string() + " is not spax's Poisson plugin of this version";
  });
  if (!p.build) throw InputError(problem);
  return p;
}

}  // namespace

PoissonMesh poisson_mesh(const std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3f>& normals, const PoissonOptions& o) {
  if (points.size() < 100) throw InputError("mesh: " + std::to_string(points.size()) + " points are too few for a surface (at least 100)");
  if (normals.size() != points.size()) throw InputError("mesh: " + std::to_string(normals.size()) + " normals for " + std::to_string(points.size()) + " points");
  if (o.depth < 4 || o.depth > 12) throw InputError("mesh: an octree depth of " + std::to_string(o.depth) + " (use 4..12)");
  const Plugin& p = plugin(o.plugin);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(INFINITY), high = -low;
  for (const SurfacePoint& s : points) low = low.cwiseMin(s.position), high = high.cwiseMax(s.position);
  // Poisson's cell: its cube is 1.1× the cloud's largest side (Open3D's default), cut 2^depth times.
  const double first_cell = 1.1 * (high - low).maxCoeff() / std::ldexp(1.0, o.depth);
  std::vector<double> xyz, n;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) xyz.push_back(points[i].position[k]), n.push_back(normals[i][k]);
  std::size_t base = 0;
  if (o.support_plane) {
    std::vector<Eigen::Vector2d> foot;
    for (const SurfacePoint& s : points)
      if (std::abs(s.position.z()) <= o.base_band_mm) foot.emplace_back(s.position.x(), s.position.y());
    const std::vector<Eigen::Vector2d> hull = convex_hull(foot);
    if (hull.size() >= 3) {
      Eigen::Vector2d a = hull[0], b = hull[0];
      for (const auto& h : hull) a = a.cwiseMin(h), b = b.cwiseMax(h);
      const double step = first_cell / 2;
      for (double y = a.y() + step / 2; y < b.y(); y += step)
        for (double x = a.x() + step / 2; x < b.x(); x += step)
          if (inside_convex(hull, {x, y})) xyz.insert(xyz.end(), {x, y, 0.0}), n.insert(n.end(), {0.0, 0.0, -1.0}), ++base;
    }
  }
  PoissonMesh out;
  out.base_points = base;
  // One thread: Open3D's threads sum in an order that changes the vertices in their last float
  // bits from run to run, and the same capture must give the same mesh (and atlas).
  auto solve = [&](double scale) {
    const SpaxPoissonInput in{xyz.data(), n.data(), xyz.size() / 3, o.depth, scale, o.target_triangles, 1};
    SpaxPoissonMesh m;
    char error[512] = {};
    if (p.build(&in, &m, error, sizeof error) != 0) throw InputError(std::string("mesh: Poisson reconstruction failed: ") + error);
    TriangleMesh mesh;
    for (std::size_t v = 0; v < m.vertex_count; ++v)
      mesh.positions.emplace_back(static_cast<float>(m.vertices[3 * v]), static_cast<float>(m.vertices[3 * v + 1]), static_cast<float>(m.vertices[3 * v + 2]));
    for (std::size_t f = 0; f < m.face_count; ++f) mesh.faces.push_back({m.faces[3 * f], m.faces[3 * f + 1], m.faces[3 * f + 2]});
    p.release(&m);
    if (mesh.faces.empty()) throw InputError("mesh: Poisson reconstruction gave no surface");
    // Slivers Poisson leaves (an area of float rounding) would fail the mesh checks, and its
    // marching cubes can make sheets touch along an edge: both mended without opening the surface.
    collapse_degenerate_faces(mesh);
    split_non_manifold(mesh);
    return mesh;
  };
  // Where the points leave the indicator function free (a sparse capture's gaps) the surface can
  // run into the octree's cube and be cut open there: then the cube is grown (cells 36 % larger)
  // and the surface solved again.
  out.scale = 1.1;
  out.mesh = solve(out.scale);
  out.closed = closed_surface(out.mesh);
  if (!out.closed) {
    TriangleMesh wider = solve(1.5);
    if (closed_surface(wider)) out.mesh = std::move(wider), out.closed = true, out.scale = 1.5;
  }
  const double cell = out.scale * (high - low).maxCoeff() / std::ldexp(1.0, o.depth);
  compute_vertex_normals(out.mesh);
  // Unseen: no measured point within 1.5 of Poisson's cells; a measured part's vertex lies within
  // a cell of the points that made it, whatever their spacing (several views' points over one
  // spot make a median neighbour distance far below it).
  std::vector<Eigen::Vector3d> positions;
  for (const SurfacePoint& s : points) positions.push_back(s.position);
  out.unseen_mm = o.unseen_mm > 0 ? o.unseen_mm : 1.5 * cell;
  const PointGrid grid(positions, std::max(out.unseen_mm, 0.1));
  out.unseen.resize(out.mesh.positions.size());
  // A seen vertex's normal is the mean of the measured normals within that distance on its side
  // of the surface (the cloud's are fitted over many points; a face of Poisson's is two cells
  // across, its normal tilted by the points' noise over that span), else the faces'.
  const double radius = o.normal_radius_mm > 0 ? o.normal_radius_mm : out.unseen_mm;
  parallel_for(out.mesh.positions.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      const Eigen::Vector3d q = out.mesh.positions[v].cast<double>();
      out.unseen[v] = grid.nearest(q, out.unseen_mm) >= out.unseen_mm;
      if (out.unseen[v] || !o.measured_normals) continue;
      const Eigen::Vector3f face = out.mesh.normals[v];
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      grid.within(q, radius, [&](std::uint32_t j) {
        if (normals[j].dot(face) > 0) sum += normals[j];
      });
      if (sum.squaredNorm() > 0) out.mesh.normals[v] = sum.normalized();
    }
  });
  return out;
}

}  // namespace spax
