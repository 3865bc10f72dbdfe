#include "fit/geometry/poisson_mesh.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <mutex>

#include "fit/geometry/point_grid.hpp"
#include "fit/geometry/poisson_plugin.h"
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
  std::vector<double> xyz(3 * points.size()), n(3 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) xyz[3 * i + static_cast<std::size_t>(k)] = points[i].position[k], n[3 * i + static_cast<std::size_t>(k)] = normals[i][k];
  const SpaxPoissonInput in{xyz.data(), n.data(), points.size(), o.depth, o.target_triangles, static_cast<int>(default_thread_count())};
  SpaxPoissonMesh m;
  char error[512] = {};
  if (p.build(&in, &m, error, sizeof error) != 0) throw InputError(std::string("mesh: Poisson reconstruction failed: ") + error);
  PoissonMesh out;
  for (std::size_t v = 0; v < m.vertex_count; ++v)
    out.mesh.positions.emplace_back(static_cast<float>(m.vertices[3 * v]), static_cast<float>(m.vertices[3 * v + 1]), static_cast<float>(m.vertices[3 * v + 2]));
  for (std::size_t f = 0; f < m.face_count; ++f) out.mesh.faces.push_back({m.faces[3 * f], m.faces[3 * f + 1], m.faces[3 * f + 2]});
  p.release(&m);
  if (out.mesh.faces.empty()) throw InputError("mesh: Poisson reconstruction gave no surface");
  // Slivers Poisson leaves (an area of float rounding) would fail the mesh checks.
  remove_degenerate_faces(out.mesh);
  out.closed = closed_surface(out.mesh);
  compute_vertex_normals(out.mesh);
  // Unseen: no point of the cloud near the vertex.
  std::vector<Eigen::Vector3d> positions;
  for (const SurfacePoint& s : points) positions.push_back(s.position);
  double spacing = 1;
  {
    const PointGrid coarse(positions, 2.0);
    std::vector<double> nn;
    for (std::size_t i = 0; i < positions.size(); i += std::max<std::size_t>(1, positions.size() / 2000)) {
      double best = 10;
      coarse.within(positions[i], 2.0, [&](std::uint32_t j) {
        if (j != i) best = std::min(best, (positions[j] - positions[i]).norm());
      });
      nn.push_back(best);
    }
    std::nth_element(nn.begin(), nn.begin() + static_cast<std::ptrdiff_t>(nn.size() / 2), nn.end());
    spacing = nn[nn.size() / 2];
  }
  out.unseen_mm = o.unseen_mm > 0 ? o.unseen_mm : 3 * spacing;
  const PointGrid grid(positions, std::max(out.unseen_mm, 0.1));
  out.unseen.resize(out.mesh.positions.size());
  parallel_for(out.mesh.positions.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) out.unseen[v] = grid.nearest(out.mesh.positions[v].cast<double>(), out.unseen_mm) >= out.unseen_mm;
  });
  return out;
}

}  // namespace spax
