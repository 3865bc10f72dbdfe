// Object: a whole object — a triangle mesh in mm and its appearance over it, either one texel
// per region (each face's region picks its texel) or a texture over the mesh's UVs (texel (x, y)
// at UV (x / (width − 1), y / (height − 1)), as a heightfield's texels sit on its samples).
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/material/material.hpp"
#include "render/material/representation.hpp"
#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct Object {
  enum class Texels { PerRegion, Uv };
  std::string name;
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<const Representation> appearance;
  Texels texels = Texels::PerRegion;
  // PerRegion: region r is texel (r, 0). Uv: the region of each texel (empty: one region).
  std::vector<std::uint16_t> texel_regions;
  std::vector<std::string> region_names;
  std::map<std::string, std::string> metadata;
};

// Throws InputError when the parts do not fit together: no mesh or appearance, a PerRegion
// appearance whose width is not the region count or whose height is not 1, a Uv appearance on a
// mesh without UVs, an invalid mesh (validate_mesh).
void validate_object(const Object& object);

// A scanned object's material (Material::mesh set) as an Object: its primary representation over
// the mesh's UVs, its texel regions and metadata. InputError for a material without a mesh.
Object object_of(const Material& material);

}  // namespace spax
