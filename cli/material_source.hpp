// Resolving a MATERIAL argument: a .spax file, a folder of EXR maps, builtin:tile (--resolution, --seed) or
// builtin:chart (--spectra FILE). The options each subcommand accepts for that are in material_options().
#pragma once
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "render/material/material.hpp"

namespace spax::cli {

std::vector<OptionSpec> material_options();
// What a command's --help says of MATERIAL and those options (after its own text).
extern const char kMaterialSourceHelp[];
Material load_material(const std::string& argument, const Args& args);
// InputError naming `argument` when the material is a scanned object (Material::mesh), for the
// commands that take flat materials only so far (`what`: the command and its output).
void require_flat(const Material& material, const std::string& argument, const std::string& what);

}  // namespace spax::cli
