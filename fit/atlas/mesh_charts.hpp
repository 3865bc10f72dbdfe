// A closed mesh cut into charts for a texture atlas: connected sets of faces whose normals (the
// mesh's smooth ones where it has them) stay within a cone (so each flattens with little
// stretch), grown from seeds by geodesic distance and
// re-centred a few times (Lloyd iterations, as in Sander et al. 2003, "Multi-chart geometry
// images"), so that charts come out round rather than as strips.
#pragma once
#include <cstdint>
#include <vector>

#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct ChartOptions {
  double max_angle_deg = 65;   // a face's normal from its chart's mean normal, at most
  int lloyd_iterations = 3;    // re-centring passes after the first greedy growth
  std::size_t min_faces = 64;  // smaller charts (and patches no chart took) join the neighbour whose normal is nearest
  double min_area_mm2 = 0;     // so do charts of less area (a chart costs its gutter all round)
};

// Faces that share an edge of exactly two faces (by vertex index), per face and edge k (the edge
// from corner k to k+1); UINT32_MAX across a boundary or a non-manifold edge.
std::vector<std::array<std::uint32_t, 3>> face_neighbours(const TriangleMesh& mesh);

// The chart of every face, numbered 0..count−1 (each one connected).
std::vector<std::uint32_t> segment_charts(const TriangleMesh& mesh, const ChartOptions& options, std::uint32_t& count);

}  // namespace spax
