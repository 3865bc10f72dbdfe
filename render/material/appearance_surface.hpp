// AppearanceSurface: what the renderer and the virtual scanner need of anything with appearance
// on it — the nearest hit of a ray with the texels it shows and the frame each is evaluated in,
// shadow queries, its bounds and regions — so one shading loop serves the heightfield of a flat
// sample and the mesh of a whole object.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/material/representation.hpp"
#include "render/material/texel_footprint.hpp"
#include "render/surface/ray.hpp"
#include "render/surface/triangle_mesh.hpp"

namespace spax {

inline const LocalFrame kWorldAxes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};

struct AppearanceHit {
  Vec3 position;            // mm
  Vec3 normal;              // the smooth normal, facing the ray's origin: cosines
  Vec3 offset_normal;       // the geometric normal on the same side: where shadow rays start
  TexelFootprint footprint;
  // The frame each footprint texel is evaluated in (the unused ones stay the world's axes).
  LocalFrame frames[4] = {kWorldAxes, kWorldAxes, kWorldAxes, kWorldAxes};
  std::int32_t texel = -1;  // the nearest texel
};

class AppearanceSurface {
public:
  virtual ~AppearanceSurface() = default;
  virtual const std::string& name() const = 0;
  virtual const Representation& representation() const = 0;
  virtual std::optional<AppearanceHit> intersect(const Ray& ray, TextureFilter filter) const = 0;
  // Whether anything blocks the ray for t in (epsilon(), t_max).
  virtual bool occluded(const Ray& ray, double t_max) const = 0;
  virtual TriangleMesh::Box bounds() const = 0;
  // How far shadow rays start off the surface (mm).
  virtual double epsilon() const = 0;
  // True for a whole object, seen and lit from any side; false for a heightfield, which has a
  // horizon: lights and views must be above it.
  virtual bool closed() const = 0;
  // The region of each texel (empty: none) and the regions' names.
  virtual const std::vector<std::uint16_t>& regions() const = 0;
  virtual const std::vector<std::string>& region_names() const = 0;
};

}  // namespace spax
