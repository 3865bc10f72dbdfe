// A triangle mesh in millimetres: what a whole object's surface is. Positions, smooth normals,
// optional tangents (the anisotropy direction field) and UVs (the texture's coordinates), faces
// and the region of each face.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/brdf/local_frame.hpp"

namespace spax {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;  // mm
  std::vector<Eigen::Vector3f> normals;    // per vertex, unit; empty: computed (area-weighted)
  std::vector<Eigen::Vector3f> tangents;   // per vertex, unit, ⊥ normal; empty: none
  std::vector<Eigen::Vector2f> uvs;        // per vertex; empty: none
  std::vector<std::array<std::uint32_t, 3>> faces;  // counter-clockwise seen from outside
  std::vector<std::uint16_t> face_region;  // per face; empty: all region 0

  struct Box {
    Vec3 low, high;
  };
  Box bounds() const;
  double face_area(std::size_t f) const;
  double surface_area() const;
};

// Throws InputError naming `source` and the element for: no faces, a non-finite position,
// normal or UV, an index past the vertices, a face whose area is zero (or below 1e-12 of the
// bounding box's squared diagonal: degenerate), arrays of the wrong length, region indices past
// `regions` (when given).
void validate_mesh(const TriangleMesh& mesh, const std::string& source, std::size_t regions = 0);

// Whether face f is degenerate by validate_mesh's rule: repeated vertices, or an area at or below
// 1e-12 of the squared diagonal of the mesh's bounding box.
bool degenerate_face(const TriangleMesh& mesh, std::size_t f, double diagonal2);
// Whether every edge lies in exactly two faces: a closed surface, with no boundary and no edge
// shared by three or more faces.
bool closed_surface(const TriangleMesh& mesh);

// Area-weighted vertex normals from the faces (replacing any given).
void compute_vertex_normals(TriangleMesh& mesh);

// Barycentric interpolation over face f at (b1, b2) (the weights of its second and third vertex).
template <typename T>
T interpolate(const std::vector<T>& values, const std::array<std::uint32_t, 3>& face, double b1, double b2) {
  return static_cast<float>(1 - b1 - b2) * values[face[0]] + static_cast<float>(b1) * values[face[1]] + static_cast<float>(b2) * values[face[2]];
}

}  // namespace spax
