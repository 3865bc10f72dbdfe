// Material: a heightfield, the representations evaluated on it (texel (x, y) sits on height
// sample (x, y)), named regions for reports, and metadata (provenance, units, colour data); or,
// for a scanned object, the mesh its texels lie on over UVs.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/surface/heightfield.hpp"
#include "render/surface/triangle_mesh.hpp"
#include "render/material/representation.hpp"

namespace spax {

// A per-texel float map that travels with a material without being part of its appearance:
// a fit's residual, iterations and flags.
struct AuxiliaryMap {
  std::string name, meaning;
  std::vector<float> values;  // texel-major, one per texel
};

struct Material {
  std::string name;
  Heightfield heightfield;
  std::vector<std::shared_ptr<const Representation>> representations;
  // Region of each texel (index into region_names); region 0 may be "none" (not in statistics).
  std::vector<std::uint16_t> regions;
  std::vector<std::string> region_names;
  std::map<std::string, std::string> metadata;
  std::vector<AuxiliaryMap> auxiliary;
  // A whole object's surface (with UVs and tangents): its texels lie over the mesh's UVs, texel
  // (x, y) at UV (x / (width − 1), y / (height − 1)), in the frame of the mesh's normal and tangent
  // field, and the heightfield is flat, giving only the texels' count and pitch. Null for a flat
  // sample, whose texels sit on the heightfield's samples.
  std::shared_ptr<const TriangleMesh> mesh;

  const Representation& primary() const { return *representations.front(); }
};

}  // namespace spax
