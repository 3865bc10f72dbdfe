// A whole object's cloud (with oriented normals) to a watertight mesh: screened Poisson
// reconstruction and quadric decimation through spax's Open3D plugin (poisson_plugin.h), opened
// on first use. Vertices far from every point (parts no camera saw, which Poisson closes over)
// are flagged.
#pragma once
#include <filesystem>
#include <vector>

#include "fit/geometry/triangulation.hpp"
#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct PoissonOptions {
  int depth = 8;                      // the octree's depth: 2⁸ cells across the cloud's box
  std::size_t target_triangles = 0;   // 0: Poisson's own
  // A vertex farther than this from every point is flagged unseen; 0: 1.5 of Poisson's cells
  // (a measured surface's vertices lie within about one cell of the points that made it).
  double unseen_mm = 0;
  // The object stands on z = 0 (a turntable's top, a dome's floor), where no camera sees it:
  // Poisson is given the plane under the footprint of the points within `base_band_mm` of it
  // (their convex hull, sampled at half a cell, normals down), so the base closes flat on the
  // plane instead of bulging below it or leaving a hole where Poisson's box cuts it. Its
  // vertices are flagged unseen like any part closed over. No base when no point comes that near.
  bool support_plane = true;
  // Seen vertices' normals from the cloud's within `normal_radius_mm` (0: the unseen distance)
  // rather than from the faces.
  bool measured_normals = true;
  double normal_radius_mm = 0;
  double base_band_mm = 2;
  std::filesystem::path plugin;       // libspax_poisson.so (the caller knows where it is installed)
};

struct PoissonMesh {
  TriangleMesh mesh;                 // mm, the cloud's frame, normals from the faces
  std::vector<std::uint8_t> unseen;  // per vertex: 1 where no point is near (closed over, not measured)
  double unseen_mm = 0;              // the distance that flags it
  bool closed = false;  // every edge in exactly two faces (after the repairs of mesh_repair.hpp)
  std::size_t base_points = 0;  // points of the support plane given to Poisson
  double scale = 1.1;           // the octree's cube over the cloud's largest side (1.5 where 1.1 left the surface open)
};

// InputError when the plugin cannot be loaded (naming where it looked), the cloud has under 100
// points or normals of another count, or the budget is absurd.
PoissonMesh poisson_mesh(const std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3f>& normals, const PoissonOptions& options);

}  // namespace spax
