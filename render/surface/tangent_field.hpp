// A tangent field for a mesh that has none (a reconstructed one): the circumference around an
// axis, c = a × (p − its foot on the axis), projected onto each vertex's tangent plane. On a
// surface of revolution about that axis it is the direction the built-in vase's brushing runs
// (and its caps get circles too), it depends only on the surface, never on how the mesh is cut
// into charts, and it turns smoothly. Where it is undefined it blends into another direction: on
// the axis itself (within 2 % of the mesh's radius) into `reference`, and where the surface faces
// along the circumference (the circumference projects to under 0.3 of itself: a handle's flat
// side) into the axis projected onto the tangent plane.
#pragma once
#include "render/surface/triangle_mesh.hpp"

namespace spax {

// Per-vertex unit tangents ⊥ the vertex normals (computed from the faces if there are none);
// the axis runs through the origin along `axis`.
void tangents_around_axis(TriangleMesh& mesh, const Vec3& axis = Vec3::UnitZ(), const Vec3& reference = Vec3::UnitX());

}  // namespace spax
