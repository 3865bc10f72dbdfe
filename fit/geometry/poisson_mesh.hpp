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
  // A vertex farther than this from every point is flagged unseen; 0: three times the cloud's
  // median spacing (its points' median distance to their nearest neighbour).
  double unseen_mm = 0;
  std::filesystem::path plugin;       // libspax_poisson.so (the caller knows where it is installed)
};

struct PoissonMesh {
  TriangleMesh mesh;                 // mm, the cloud's frame, normals from the faces
  std::vector<std::uint8_t> unseen;  // per vertex: 1 where no point is near (closed over, not measured)
  double unseen_mm = 0;              // the distance that flags it
  bool closed = false;  // every edge in exactly two faces (after slivers are dropped)
};

// InputError when the plugin cannot be loaded (naming where it looked), the cloud has under 100
// points or normals of another count, or the budget is absurd.
PoissonMesh poisson_mesh(const std::vector<SurfacePoint>& points, const std::vector<Eigen::Vector3f>& normals, const PoissonOptions& options);

}  // namespace spax
