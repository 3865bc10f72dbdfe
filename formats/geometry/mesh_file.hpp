// Triangle meshes from files (PLY, OBJ, glTF/GLB and the other formats assimp reads) and to
// binary PLY. Reading goes through assimp; spax checks what it gets (triangle_mesh.hpp's rules),
// converts units and the up axis, and places the object on z = 0 centred on the z axis.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct MeshReadOptions {
  // Millimetres per file unit; empty: the format's own (glTF: metres, by its specification),
  // otherwise 1 (a file in mm).
  std::optional<double> mm_per_unit;
  std::optional<double> size_mm;  // scale so the largest side of the bounding box is this
  // The file's up axis; empty: the format's own (glTF: +y), otherwise +z.
  std::optional<char> up;
  // True: the coordinates as written (a truth spax wrote in the object's frame), not placed on
  // z = 0 about the axis.
  bool keep_placement = false;
};

struct MeshFile {
  TriangleMesh mesh;  // mm, z up, its base on z = 0 centred on the z axis
  std::vector<std::string> region_names;  // the file's materials, one region each (per face)
};

// InputError naming the file and the element for a file that is not a mesh, one without
// triangles, non-finite or out-of-range data, degenerate faces, and sizes outside 5–2000 mm
// (absurd units: the message says how to give them).
MeshFile read_mesh(const std::filesystem::path& path, const MeshReadOptions& options = {});

// Binary little-endian PLY: vertices (x, y, z, nx, ny, nz in mm; s, t when the mesh has UVs, as
// spax holds them: a texel centre at column/(width − 1), row/(height − 1), row 0 the image's first;
// and a float `quality` when given: e.g. 1 where a reconstruction closed over what no camera
// saw) and faces (vertex_indices
// and the face's region as a ushort "region"); what MeshLab, CloudCompare, Open3D and assimp read.
std::string mesh_ply_bytes(const TriangleMesh& mesh, const std::string& comment, const std::vector<float>* vertex_quality = nullptr);

}  // namespace spax
