// A Lambert + Ward SVBRDF as glTF 2.0 (material.gltf + material.bin + PNG textures): the
// heightfield as a displaced grid mesh in metres (Y up) with normals, tangents and UVs, and the
// metallic-roughness material with KHR_materials_specular, KHR_materials_ior (ior 0: F0 given
// directly) and KHR_materials_anisotropy. glTF is RGB and GGX, so two things are approximate and
// the file says so in asset.extras.spax: colours are kd and ks under one illuminant in sRGB, and
// each Ward lobe is the GGX lobe of the numerical fit (render/ward_ggx_fit.hpp), whose error is
// reported.
#pragma once
#include <filesystem>
#include <string>

#include "render/material.hpp"

namespace spax {

struct GltfExportOptions {
  std::string illuminant = "D65";  // kd and ks become sRGB as seen under it (white-balanced)
};

struct GltfExportReport {
  std::size_t vertices = 0, triangles = 0, texels = 0;
  double lobe_rel_rmse_mean = 0, lobe_rel_rmse_max = 0;  // Ward → GGX fit error over the texels
  double identity_rel_rmse_mean = 0;                      // what α_GGX = α_Ward would leave
  std::size_t specular_clamped = 0;  // texels whose ks exceeds glTF's specular limit of 1 even at scale 1
  std::size_t lobe_fits = 0;         // distinct Ward → GGX fits made (table nodes)
};

// Writes DIR (which must not exist yet) through a temporary folder renamed at the end.
// InputError for a material glTF cannot hold (anything but a Lambert + Ward SVBRDF).
GltfExportReport export_gltf(const std::filesystem::path& dir, const Material& material, const GltfExportOptions& options = {});

}  // namespace spax
