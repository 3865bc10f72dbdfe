// The heightfield (or a scanned object's mesh) as a triangle mesh for exports: a vertex per sample, centred on the tile, in
// metres, in spax's frame (z up), with the smooth normals, spax's reference tangents (the frame
// its normal maps and anisotropy angles are in) and UVs at the texel centres; and as binary PLY.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "render/surface/heightfield.hpp"
#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct GridMesh {
  std::size_t vertices = 0;
  std::vector<float> positions, normals, uvs;  // 3, 3 and 2 per vertex
  std::vector<float> tangents;                 // 4 per vertex: tangent and handedness (+1: bitangent = normal × tangent)
  std::vector<std::uint32_t> indices;          // counter-clockwise seen from above
};

// UV v runs up the tile (OBJ, PLY, Mitsuba, pbrt), or down it with v_down (glTF's top-left origin).
GridMesh grid_mesh(const Heightfield& heightfield, bool v_down);
// A scanned object's mesh (mm, with normals, tangents and spax's UVs over a width × height
// texture) the same way: metres, its frame (the tangent projected ⊥ the normal, handedness +1),
// UVs moved to the exported images' texel centres (spax puts texel x at u = x / (width − 1)).
GridMesh object_grid_mesh(const TriangleMesh& mesh, std::size_t width, std::size_t height, bool v_down);

// Binary little-endian PLY: float x y z nx ny nz u v per vertex, triangles as uchar/uint lists.
std::string grid_mesh_ply(const GridMesh& mesh, const std::string& comment);

}  // namespace spax
