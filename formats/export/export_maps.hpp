// What every RGB, GGX-only export (glTF, MaterialX, Mitsuba, pbrt) needs of a Lambert + Ward
// SVBRDF, per texel: kd and ks as linear sRGB under one illuminant, each Ward lobe's GGX fit
// (render/brdf/ward_ggx_fit.hpp) and the lobe's axes; with the fit's error over the texels.
#pragma once
#include "formats/geometry/grid_mesh.hpp"
#include <filesystem>
#include <functional>
#include <utility>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/material/material.hpp"
#include "render/material/svbrdf_ward.hpp"

namespace spax {

struct ExportMaps {
  std::size_t width = 0, height = 0;
  std::vector<Eigen::Vector3f> kd, ks;     // linear sRGB under the illuminant, white-balanced to it, ≥ 0
  std::vector<float> ggx_x, ggx_y;         // GGX α along the Ward frame's tangent and bitangent (0 with LobeFit::None)
  std::vector<float> scale;                // GGX lobe × scale ≈ Ward lobe
  std::vector<float> f0;                   // Schlick F0 (1 without Fresnel: F = 1)
  std::vector<float> phi;                  // the Ward frame's turn from the surface tangent
  std::vector<Eigen::Vector3f> normal, tangent;  // shading normal and the Ward frame's x axis, in the surface frame (tangent space)
  std::vector<float> lobe_error;           // relative RMSE of the fit
  double lobe_error_mean = 0, lobe_error_max = 0, identity_error_mean = 0;  // over the texels; identity: α_GGX = α_Ward
  std::size_t fits = 0;                    // distinct GGX fits made
  std::size_t over_limit = 0;              // texels whose ks · scale passed the limit even at scale 1
  // Image index of a texel: rows flipped, so an image's top row is the tile's high y.
  std::size_t pixel(std::size_t x, std::size_t y) const { return (height - 1 - y) * width + x; }
};

struct ExportOptions {
  std::string illuminant = "D65";  // kd and ks become sRGB as seen under it (white-balanced)
};

// What an export wrote and what its approximations cost.
struct ExportReport {
  std::size_t vertices = 0, triangles = 0, texels = 0;
  bool ggx = true;                                        // the lobes went out as fitted GGX
  double lobe_rel_rmse_mean = 0, lobe_rel_rmse_max = 0;  // Ward → GGX fit error over the texels
  double identity_rel_rmse_mean = 0;                      // what α_GGX = α_Ward would leave
  std::size_t over_limit = 0;                             // texels whose specular passed the target's limit even at scale 1
  std::size_t lobe_fits = 0;                              // distinct Ward → GGX fits made
  std::vector<std::string> files;
};

// InputError unless the maps and the heightfield agree in size and make a grid mesh (≥ 2 × 2).
void check_export_grid(const Material& material, const Representation& maps, const std::filesystem::path& out);
// The Lambert + Ward SVBRDF of a material an export of `target` to `out` can hold; InputError
// naming what would be lost otherwise (and check_export_grid's).
const SvbrdfWard& exportable_svbrdf(const Material& material, const std::filesystem::path& out, const std::string& target);

enum class LobeFit { Ggx, None };  // None: targets that take Ward's own α (the GGX maps stay empty)
// With specular_limit > 0 (glTF's F90 ≤ 1), texels whose ks · scale would pass it take the fit
// with the scale held at 1.
ExportMaps export_maps(const SvbrdfWard& svbrdf, const std::string& illuminant, double specular_limit = 0, LobeFit fit = LobeFit::Ggx);
// The report's lobe figures from the maps.
ExportReport lobe_report(const ExportMaps& maps);

// " The material is approximated from …" when spax export --approximate made it (render/material/nearest_svbrdf.hpp), else "".
std::string approximation_note(const Material& material);

// An EXR texture (rows as ExportMaps::pixel) of the named channels; value(texel, out) fills them.
void write_texture_exr(const std::filesystem::path& path, const ExportMaps& maps, const std::vector<std::string>& channels,
                       const std::function<void(std::size_t texel, float* out)>& value);

// The same for three colour channels (R, G, B), one channel (Y), and the shading normals encoded
// as tangent-space normal maps are (n/2 + 1/2).
void write_colour_exr(const std::filesystem::path& path, const ExportMaps& maps, const std::function<Eigen::Vector3f(std::size_t texel)>& colour);
void write_scalar_exr(const std::filesystem::path& path, const ExportMaps& maps, const std::function<float(std::size_t texel)>& value);
void write_normal_map_exr(const std::filesystem::path& path, const ExportMaps& maps);
// The material's surface as an export's mesh (formats/geometry/grid_mesh.hpp): the heightfield's
// grid, or a scanned object's mesh.
GridMesh export_mesh(const Material& material, bool v_down);
// The heightfield's grid as mesh.ply (UV v up the tile) in `folder` (the PLY targets refuse objects).
void write_mesh_ply(const std::filesystem::path& folder, const Material& material);

// For targets whose lobe axes follow the mesh's u and v: the widths of a lobe with αx along φ
// and αy across it, along u and v (√ of its second moments): exact when φ is a multiple of 90°.
std::pair<double, double> axis_aligned_alpha(double alpha_x, double alpha_y, double phi);

}  // namespace spax
