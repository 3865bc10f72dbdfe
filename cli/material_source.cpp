#include "cli/material_source.hpp"

#include "cli/number_arguments.hpp"
#include "cli/object_source.hpp"
#include "formats/measured/bonn_btf.hpp"
#include "formats/measured/bonn_btf_material.hpp"
#include "formats/material/exr_maps.hpp"
#include "formats/material/spax_material.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "render/material/builtin_materials.hpp"
#include "spectral/error.hpp"

namespace spax::cli {

const char kMaterialSourceHelp[] =
    "\nMATERIAL is a .spax file, a Bonn .btf file, a folder of EXR maps (spax convert) or a built-in\n"
    "material, builtin:tile or builtin:chart, for which --resolution N sets its texels per side, --seed S\n"
    "its random details and --spectra FILE (builtin:chart) its patches, one per reflectance spectrum.\n";

std::vector<OptionSpec> material_options() { return {{"--spectra", true}, {"--resolution", true}, {"--seed", true}}; }

Material load_material(const std::string& argument, const Args& args) {
  if (is_object_argument(argument))
    throw InputError(argument + " is a whole object; this command takes a flat material (spax render, spax audit and spax simulate take objects)");
  if (!argument.starts_with("builtin:")) {
    for (const char* option : {"--spectra", "--resolution", "--seed"})
      if (args.get(option)) throw InputError(std::string(option) + " applies to built-in materials, not to " + argument);
    std::error_code ec;
    if (std::filesystem::is_directory(argument, ec)) return import_exr_maps(argument);
    if (argument.ends_with(".btf")) return material_from_bonn(read_bonn_btf(argument), argument);
    return read_spax(argument);
  }
  BuiltinOptions options;
  if (auto r = args.get("--resolution")) options.resolution = parse_count(*r, "--resolution");
  if (auto s = args.get("--seed")) options.seed = parse_count(*s, "--seed");
  SpectralTable spectra;
  if (auto path = args.get("--spectra")) {
    spectra = read_spectra(*path);
    options.spectra = &spectra;
  }
  return builtin_material(argument.substr(8), options);
}

void require_flat(const Material& material, const std::string& argument, const std::string& what) {
  if (material.mesh)
    throw InputError(argument + ": a scanned object (its texels lie on a mesh): " + what + " takes flat materials so far; spax render and spax audit draw objects");
}

}  // namespace spax::cli
