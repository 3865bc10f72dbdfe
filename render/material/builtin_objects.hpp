// Built-in whole objects, addressed as builtin:NAME, each sitting on z = 0 centred on the z axis
// (the turntable's): "vase" (about 80 mm tall: a surface of revolution with a handle, a glazed
// body with an embossed relief band of sub-millimetre detail, a brushed-brass rim whose
// anisotropy runs along the circumference, an unglazed foot), "sphere" (radius 20 mm, analytic
// normals) and "tile-mesh" (builtin:tile's heightfield as a mesh with its texture over UVs).
#pragma once
#include <string>
#include <vector>

#include "render/material/builtin_materials.hpp"
#include "render/material/object.hpp"

namespace spax {

struct BuiltinObjectOptions {
  std::size_t resolution = 0;  // vase and sphere: segments around (0: 512 / 256); tile-mesh: the tile's samples per side (0: 256)
  std::uint64_t seed = 1;      // tile-mesh: the tile's
};

Object builtin_object(const std::string& name, const BuiltinObjectOptions& options = {});
std::vector<std::string> builtin_object_names();
// A heightfield and its texels as a mesh: its bilinear surface sampled `subdivision` times per
// cell (0: enough for about 512 steps per side, at most 8), two triangles per step, the
// heightfield's normals and texel coordinates at each vertex, tangents along +x (the
// heightfield's frame), the same regions.
Object object_from_heightfield(const Material& material, std::size_t subdivision = 0);

}  // namespace spax
