// A whole object (its mesh through Embree, its texels per region or over UVs) as an
// AppearanceSurface. Faces are two-sided: a ray meeting a face's back sees it with its normal
// turned toward the ray, so a mesh wound inconsistently still shades.
#pragma once
#include "render/material/appearance_surface.hpp"
#include "render/material/object.hpp"
#include "render/surface/mesh_ray_caster.hpp"

namespace spax {

class ObjectSurface final : public AppearanceSurface {
public:
  // Keeps a reference to `object`; validates it (validate_object) and builds the BVH.
  explicit ObjectSurface(const Object& object);
  const std::string& name() const override { return object_.name; }
  const Representation& representation() const override { return *object_.appearance; }
  std::optional<AppearanceHit> intersect(const Ray& ray, TextureFilter filter) const override;
  bool occluded(const Ray& ray, double t_max) const override { return caster_.occluded(ray, epsilon(), t_max); }
  TriangleMesh::Box bounds() const override { return bounds_; }
  double epsilon() const override { return epsilon_; }
  bool closed() const override { return true; }
  const std::vector<std::uint16_t>& regions() const override { return regions_; }
  const std::vector<std::string>& region_names() const override { return object_.region_names; }
  const MeshRayCaster& caster() const { return caster_; }

private:
  const Object& object_;
  MeshRayCaster caster_;
  TriangleMesh::Box bounds_;
  double epsilon_;
  std::vector<std::uint16_t> regions_;
};

}  // namespace spax
