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

}  // namespace spax::cli
