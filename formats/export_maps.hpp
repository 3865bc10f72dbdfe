// What every RGB, GGX-only export (glTF, MaterialX, Mitsuba, pbrt) needs of a Lambert + Ward
// SVBRDF, per texel: kd and ks as linear sRGB under one illuminant, each Ward lobe's GGX fit
// (render/ward_ggx_fit.hpp) and the lobe's axes; with the fit's error over the texels.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/material.hpp"
#include "render/svbrdf_ward.hpp"

namespace spax {

struct ExportMaps {
  std::size_t width = 0, height = 0;
  std::vector<Eigen::Vector3f> kd, ks;     // linear sRGB under the illuminant, white-balanced to it, ≥ 0
  std::vector<float> ggx_x, ggx_y;         // GGX α along the Ward frame's tangent and bitangent
  std::vector<float> scale;                // GGX lobe × scale ≈ Ward lobe
  std::vector<float> f0;                   // Schlick F0 (1 without Fresnel: F = 1)
  std::vector<float> phi;                  // the Ward frame's turn from the surface tangent
  std::vector<float> lobe_error;           // relative RMSE of the fit
  double lobe_error_mean = 0, lobe_error_max = 0, identity_error_mean = 0;  // over the texels; identity: α_GGX = α_Ward
  std::size_t fits = 0;                    // distinct GGX fits made
  std::size_t over_limit = 0;              // texels whose ks · scale passed the limit even at scale 1
  // Image index of a texel: rows flipped, so an image's top row is the tile's high y.
  std::size_t pixel(std::size_t x, std::size_t y) const { return (height - 1 - y) * width + x; }
};

// The Lambert + Ward SVBRDF of a material an export of `target` to `out` can hold; InputError
// naming what would be lost otherwise (and if maps and heightfield differ in size).
const SvbrdfWard& exportable_svbrdf(const Material& material, const std::filesystem::path& out, const std::string& target);

// With specular_limit > 0 (glTF's F90 ≤ 1), texels whose ks · scale would pass it take the fit
// with the scale held at 1.
ExportMaps export_maps(const SvbrdfWard& svbrdf, const std::string& illuminant, double specular_limit = 0);

}  // namespace spax
