// A flat sample's material (its heightfield and texels on its samples) as an AppearanceSurface.
#pragma once
#include "render/material/appearance_surface.hpp"
#include "render/material/material.hpp"

namespace spax {

class HeightfieldSurface final : public AppearanceSurface {
public:
  // Keeps a reference to `material`; throws InputError when its maps or regions do not match
  // its heightfield.
  explicit HeightfieldSurface(const Material& material);
  const std::string& name() const override { return material_.name; }
  const Representation& representation() const override { return material_.primary(); }
  std::optional<AppearanceHit> intersect(const Ray& ray, TextureFilter filter) const override;
  bool occluded(const Ray& ray, double t_max) const override { return material_.heightfield.occluded(ray, epsilon(), t_max); }
  TriangleMesh::Box bounds() const override;
  double epsilon() const override { return 1e-4 * material_.heightfield.pitch(); }
  bool closed() const override { return false; }
  const std::vector<std::uint16_t>& regions() const override { return material_.regions; }
  const std::vector<std::string>& region_names() const override { return material_.region_names; }

private:
  const Material& material_;
};

}  // namespace spax
