// Material: a heightfield, the representations evaluated on it (texel (x, y) sits on height
// sample (x, y)), named regions for reports, and metadata (provenance, units, colour data).
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/surface/heightfield.hpp"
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

  const Representation& primary() const { return *representations.front(); }
};

}  // namespace spax
