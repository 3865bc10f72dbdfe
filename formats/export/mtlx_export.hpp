// A Lambert + Ward SVBRDF as a MaterialX 1.38 document (material.mtlx + linear EXR textures):
// oren_nayar_diffuse_bsdf (roughness 0: Lambert) under generalized_schlick_bsdf (GGX, color0 =
// ks·F0·scale, color90 = ks·scale, exponent 5: spax's Schlick term exactly) by `layer`, the
// fitted shading normals and the Ward frame's tangent through normalmap nodes, displacement
// from the heightfield. What is approximate is said in the document's header comment.
#pragma once
#include <filesystem>

#include "formats/export/export_maps.hpp"

namespace spax {

// Writes DIR (which must not exist yet) through a temporary folder renamed at the end.
ExportReport export_mtlx(const std::filesystem::path& dir, const Material& material, const ExportOptions& options = {});

}  // namespace spax
