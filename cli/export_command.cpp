// `spax export`: a material for another renderer (formats/gltf_export.hpp, …).
#include <cstdio>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/material_source.hpp"
#include "formats/gltf_export.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"

namespace spax::cli {
namespace {

const char* kExportHelp =
    "usage: spax export MATERIAL.spax --to gltf -o DIR [--illuminant NAME] [--quiet]\n\n"
    "gltf: DIR/material.gltf + material.bin + PNG textures. The heightfield becomes a displaced grid\n"
    "mesh in metres with normals, tangents and UVs; kd and ks become sRGB as seen under the\n"
    "illuminant (default D65); each Ward lobe becomes the GGX lobe of a numerical fit\n"
    "(KHR_materials_anisotropy, KHR_materials_specular, KHR_materials_ior). What is approximate, and\n"
    "the fit's error, are in asset.extras.spax and printed. Only Lambert + Ward SVBRDFs can be exported.\n";

}  // namespace

int run_export(const std::vector<std::string>& argv) {
  std::vector<OptionSpec> specs = {{"--to", true}, {"-o", true}, {"--illuminant", true}, {"--quiet", false}};
  for (const auto& s : material_options()) specs.push_back(s);
  const Args args(argv, 2, specs, "spax export");
  if (args.help()) return std::cout << kExportHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax export: give one material (spax export MATERIAL.spax --to gltf -o DIR)");
  const std::string target = args.required("--to"), out = args.required("-o");
  if (target != "gltf") throw InputError("--to '" + target + "': spax exports gltf so far (mtlx, mitsuba, mitsuba3 and pbrt are not built yet)");
  GltfExportOptions options;
  options.illuminant = args.get_or("--illuminant", "D65");
  illuminant_by_name(options.illuminant);  // an unknown name fails here, before the material is read
  const Material material = load_material(args.positional()[0], args);
  const GltfExportReport r = export_gltf(out, material, options);
  if (!args.flag("--quiet"))
    std::printf("%s: %zu vertices, %zu triangles; Ward → GGX fit: relative RMSE %.3f mean, %.3f max over %zu texels (%.3f with α_GGX = α_Ward), "
                "%zu fits; %zu texels' specular clamped to glTF's 1\n",
                out.c_str(), r.vertices, r.triangles, r.lobe_rel_rmse_mean, r.lobe_rel_rmse_max, r.texels, r.identity_rel_rmse_mean, r.lobe_fits,
                r.specular_clamped);
  return 0;
}

}  // namespace spax::cli
