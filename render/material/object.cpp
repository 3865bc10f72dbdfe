#include "render/material/object.hpp"

#include <algorithm>

#include "spectral/error.hpp"

namespace spax {

void validate_object(const Object& object) {
  if (!object.mesh) throw InputError("object '" + object.name + "' has no mesh");
  if (!object.appearance) throw InputError("object '" + object.name + "' has no appearance");
  const Representation& rep = *object.appearance;
  validate_mesh(*object.mesh, object.name, object.texels == Object::Texels::PerRegion ? rep.width() : 0);
  if (object.texels == Object::Texels::PerRegion) {
    if (rep.height() != 1 || rep.width() != std::max<std::size_t>(object.region_names.size(), 1))
      throw InputError("object '" + object.name + "': a per-region appearance needs one texel per region (" +
                       std::to_string(object.region_names.size()) + "), not " + std::to_string(rep.width()) + "x" + std::to_string(rep.height()));
  } else {
    if (object.mesh->uvs.empty()) throw InputError("object '" + object.name + "': a textured appearance needs UVs on the mesh");
    if (!object.texel_regions.empty() && object.texel_regions.size() != rep.width() * rep.height())
      throw InputError("object '" + object.name + "': its region map does not match its texture");
  }
}

Object object_of(const Material& material) {
  if (!material.mesh) throw InputError("material '" + material.name + "' is a flat sample, not an object (it has no mesh)");
  Object o;
  o.name = material.name, o.mesh = material.mesh, o.appearance = material.representations.front();
  o.texels = Object::Texels::Uv;
  o.texel_regions = material.regions, o.region_names = material.region_names, o.metadata = material.metadata;
  validate_object(o);
  return o;
}

}  // namespace spax
