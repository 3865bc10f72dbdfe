// A Lambert + Ward SVBRDF as glTF 2.0 (material.gltf + material.bin + PNG textures): the
// heightfield as a displaced grid mesh in metres (Y up) with normals, tangents and UVs, and the
// metallic-roughness material with KHR_materials_specular, KHR_materials_ior (ior 0: F0 given
// directly) and KHR_materials_anisotropy. glTF is RGB and GGX, so two things are approximate and
// the file says so in asset.extras.spax: colours are kd and ks under one illuminant in sRGB, and
// each Ward lobe is the GGX lobe of the numerical fit (render/brdf/ward_ggx_fit.hpp), whose error is
// reported.
#pragma once
#include <filesystem>
#include <string>

#include "formats/export/export_maps.hpp"

namespace spax {

// Writes DIR (which must not exist yet) through a temporary folder renamed at the end.
// InputError for a material glTF cannot hold (anything but a Lambert + Ward SVBRDF).
ExportReport export_gltf(const std::filesystem::path& dir, const Material& material, const ExportOptions& options = {});

}  // namespace spax
