// `spax export`: a material for another renderer (formats/*_export.hpp).
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/material_source.hpp"
#include "formats/export/gltf_export.hpp"
#include "formats/export/mitsuba_export.hpp"
#include "formats/export/mtlx_export.hpp"
#include "formats/export/pbrt_export.hpp"
#include "render/material/nearest_svbrdf.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"

namespace spax::cli {
namespace {

const char* kExportHelp =
    "usage: spax export MATERIAL.spax --to gltf|mtlx|mitsuba|mitsuba3|pbrt -o DIR [--illuminant NAME] [--approximate] [--quiet]\n\n"
    "Writes the material for another renderer into DIR (which must not exist). Colours are kd and ks\n"
    "as seen under the illuminant (default D65) in linear or sRGB-encoded Rec.709; Ward lobes become\n"
    "the GGX lobes of a numerical fit, whose error is printed. What each target holds exactly and what\n"
    "approximately is written into its files (glTF: asset.extras.spax; the others: a header comment).\n"
    "  gltf  material.gltf + material.bin + PNG textures: the heightfield as a displaced grid mesh (m),\n"
    "        KHR_materials_anisotropy, KHR_materials_specular, KHR_materials_ior\n"
    "  mtlx  material.mtlx (MaterialX 1.38) + linear EXR textures: oren_nayar_diffuse_bsdf under\n"
    "        generalized_schlick_bsdf, normal and tangent maps, displacement from the heightfield\n"
    "  mitsuba   scene.xml (Mitsuba 0.6) + mesh.ply + EXR: the ward plugin (variant balanced for GM2010:\n"
    "            the lobe exact), diffuseReflectance, alphaU/alphaV per texel\n"
    "  mitsuba3  scene.xml (Mitsuba 3) + mesh.ply + EXR: normalmap over blendbsdf of diffuse and\n"
    "            roughconductor (Beckmann, Ward's own alpha)\n"
    "  pbrt      material.pbrt (pbrt-v4) + mesh.ply + EXR: mix of coateddiffuse and conductor (by F0),\n"
    "            Trowbridge-Reitz u/v roughness from the fit, normal map\n"
    "Only Lambert + Ward SVBRDFs can be exported; --approximate turns a dichromatic (Blinn-Phong) material\n"
    "into the nearest one (Ward alpha = sqrt(2 / (Ke + 2)), the same peak), and says so in the files.\n";

using Exporter = std::function<ExportReport(const std::filesystem::path&, const Material&, const ExportOptions&)>;

}  // namespace

int run_export(const std::vector<std::string>& argv) {
  std::vector<OptionSpec> specs = {{"--to", true}, output_option("-o", OutputKind::NewFolder), {"--illuminant", true}, {"--approximate", false}, {"--quiet", false}};
  for (const auto& s : material_options()) specs.push_back(s);
  const Args args(argv, 2, specs, "spax export");
  if (args.help()) return std::cout << kExportHelp << kMaterialSourceHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax export: give one material (spax export MATERIAL.spax --to gltf -o DIR)");
  const std::string target = args.required("--to"), out = args.required("-o");
  const std::map<std::string, Exporter> exporters = {
      {"gltf", export_gltf}, {"mtlx", export_mtlx}, {"mitsuba", export_mitsuba}, {"mitsuba3", export_mitsuba3}, {"pbrt", export_pbrt}};
  const auto exporter = exporters.find(target);
  if (exporter == exporters.end())
    throw InputError("--to '" + target + "': use gltf, mtlx, mitsuba, mitsuba3 or pbrt");
  ExportOptions options;
  options.illuminant = args.get_or("--illuminant", "D65");
  illuminant_by_name(options.illuminant);  // an unknown name fails here, before the material is read
  Material material = load_material(args.positional()[0], args);
  // glTF carries each vertex's tangent; the others take the frame of normal maps and lobe axes from
  // the mesh's u direction, which an atlas's charts turn every which way.
  if (target != "gltf") require_flat(material, args.positional()[0], "spax export --to " + target + " (its normal maps and lobe axes would follow the atlas's u; glTF carries the tangents)");
  if (args.flag("--approximate")) material = nearest_svbrdf(material);
  const ExportReport r = exporter->second(out, material, options);
  if (!args.flag("--quiet")) {
    std::printf("%s (%s): %zu texels", out.c_str(), target.c_str(), r.texels);
    if (r.vertices) std::printf(", %zu vertices, %zu triangles", r.vertices, r.triangles);
    if (r.ggx)
      std::printf("; Ward → GGX fit: relative RMSE %.3f mean, %.3f max (%.3f with α_GGX = α_Ward), %zu fits", r.lobe_rel_rmse_mean, r.lobe_rel_rmse_max,
                  r.identity_rel_rmse_mean, r.lobe_fits);
    if (r.over_limit) std::printf("; %zu texels' specular clamped to the target's limit", r.over_limit);
    std::printf("\n");
  }
  return 0;
}

}  // namespace spax::cli
