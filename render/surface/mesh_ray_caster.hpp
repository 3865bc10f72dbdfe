// Ray casting against a triangle mesh through Embree 3: nearest hits for camera rays, any-hit
// occlusion for shadows and visibility, the closest point of the mesh to a point (distances to a
// true surface). Thread-safe for queries once built.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>

#include "render/surface/ray.hpp"
#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct MeshHit {
  double t;
  std::uint32_t face;
  double b1, b2;  // barycentric weights of the face's second and third vertex
  Vec3 position;
  Vec3 geometric_normal;  // unit, the face's, facing its counter-clockwise side
};

class MeshRayCaster {
public:
  // Keeps a reference to `mesh`, which must outlive the caster.
  explicit MeshRayCaster(const TriangleMesh& mesh);
  ~MeshRayCaster();
  MeshRayCaster(const MeshRayCaster&) = delete;
  MeshRayCaster& operator=(const MeshRayCaster&) = delete;

  const TriangleMesh& mesh() const { return mesh_; }
  std::optional<MeshHit> intersect(const Ray& ray, double t_min, double t_max) const;
  bool occluded(const Ray& ray, double t_min, double t_max) const;

  struct Closest {
    Vec3 point;
    std::uint32_t face;
    double distance;
  };
  // The point of the mesh nearest to p within `radius` mm (Embree's point query over the BVH,
  // Ericson's closest point on each candidate triangle); nothing when no face is that close.
  std::optional<Closest> closest_point(const Vec3& p, double radius) const;

private:
  struct Scene;
  const TriangleMesh& mesh_;
  std::unique_ptr<Scene> scene_;
};

}  // namespace spax
