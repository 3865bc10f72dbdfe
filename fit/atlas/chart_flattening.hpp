// One chart flattened: least-squares conformal maps (Lévy, Petitjean, Ray & Maillot 2002, "Least
// squares conformal maps for automatic texture atlas generation"), solved on Eigen's sparse
// Cholesky, scaled so its area in the plane is its area on the surface (millimetres in both),
// and turned into its smallest bounding rectangle, longer side along u, lower-left corner at 0.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct FlatChart {
  std::vector<std::uint32_t> vertices;              // the mesh's vertices the chart uses
  std::vector<Eigen::Vector2d> uv;                  // per chart vertex, mm
  std::vector<std::array<std::uint32_t, 3>> faces;  // per chart face, into `vertices`
  Eigen::Vector2d size = Eigen::Vector2d::Zero();   // the bounding rectangle, mm
  std::size_t flipped = 0;    // faces whose orientation the map reverses
  double flipped_area = 0;    // their area in the plane, mm²
};

// `faces` are the chart's, indices into mesh.faces. A chart the map cannot be solved for comes
// back with every face flipped and an infinite flipped area.
FlatChart flatten_chart(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces);
// The fallback for a small chart the conformal map folds: its faces projected onto the plane of
// their summed normal (exact for a flat chart; folds where the chart turns past 90°).
FlatChart project_chart(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces);

// Sander, Snyder, Gortler & Hoppe 2001 ("Texture mapping progressive meshes"), for one face of
// the map from the plane (mm) to the surface (mm): the L2 stretch √((Γ² + γ²)/2) and the L∞
// stretch Γ, the larger singular value of the Jacobian (1 and 1 for an isometry).
struct FaceStretch {
  double l2 = 1, linf = 1;
};
FaceStretch face_stretch(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Eigen::Vector2d& q0, const Eigen::Vector2d& q1, const Eigen::Vector2d& q2);

}  // namespace spax
