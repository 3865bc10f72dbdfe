#include "cli/material_source.hpp"

#include "cli/number_arguments.hpp"
#include "formats/spectra_file.hpp"
#include "render/builtin_materials.hpp"
#include "spectral/error.hpp"

namespace spax::cli {

std::vector<OptionSpec> material_options() { return {{"--spectra", true}, {"--resolution", true}, {"--seed", true}}; }

Material load_material(const std::string& argument, const Args& args) {
  if (!argument.starts_with("builtin:"))
    throw InputError("material '" + argument + "': only builtin:tile and builtin:chart exist so far (.spax files come with the format)");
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

}  // namespace spax::cli
