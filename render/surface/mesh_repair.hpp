// What a reconstructed mesh (Poisson's marching cubes, in float) needs before it is closed and
// manifold: slivers collapsed without opening holes, and edges shared by more than two faces
// (two sheets touching along an edge) taken apart.
#pragma once
#include <cstddef>

#include "render/surface/triangle_mesh.hpp"

namespace spax {

// Removes the degenerate faces without opening the surface: each one's shortest edge is
// collapsed (its two vertices become one), then faces that repeat a vertex and pairs of faces on
// the same three vertices (a fold the collapse leaves) are dropped with their regions, and
// vertices no face uses are removed. A closed surface stays closed; the number of faces dropped.
std::size_t collapse_degenerate_faces(TriangleMesh& mesh);

// Makes every edge manifold: the faces around an edge of three or more are paired in the order
// they turn about it (each pair one face on either side of a sheet), and a vertex whose faces
// then form several fans gets a copy per fan beyond the first (same position and attributes).
// A closed surface whose sheets touch becomes closed and manifold; the number of copies made.
std::size_t split_non_manifold(TriangleMesh& mesh);

}  // namespace spax
