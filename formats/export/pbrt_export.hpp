// A Lambert + Ward SVBRDF as a pbrt-v4 scene fragment (material.pbrt + mesh.ply + linear EXR
// textures): a `mix` of `coateddiffuse` (the glazed, dielectric texels) and `conductor` (the
// metallic ones, F0 ≥ 0.5), both Trowbridge-Reitz with the fitted GGX α (remaproughness false),
// the fitted shading normals as pbrt's normal map. The header comment says what is exact and what
// approximate.
#pragma once
#include <filesystem>

#include "formats/export/export_maps.hpp"

namespace spax {

// Writes DIR (which must not exist yet) through a temporary folder renamed at the end.
ExportReport export_pbrt(const std::filesystem::path& dir, const Material& material, const ExportOptions& options = {});

}  // namespace spax
