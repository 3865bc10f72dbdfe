// Resolving an OBJECT argument: builtin:vase, builtin:sphere, builtin:tile-mesh (--resolution,
// --seed) or a mesh file (.ply, .obj, .glb, .gltf, … through assimp) with its units, up axis and
// the models of its regions (--mesh-units, --mesh-size, --mesh-up, --assign).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "render/material/material.hpp"
#include "render/material/object.hpp"

namespace spax::cli {

// Whether a MATERIAL argument names an object: a built-in object or a mesh file by its extension.
bool is_object_argument(const std::string& argument);
// The options load_object reads (beside material_options()' --resolution and --seed).
std::vector<OptionSpec> object_options();
extern const char kObjectSourceHelp[];
// `resolution_option`: the option that sets a built-in object's resolution (simulate's
// --material-resolution, since its --resolution is the cameras').
Object load_object(const std::string& argument, const Args& args, const std::string& resolution_option = "--resolution");
// InputError when an object option is given for something that is not an object.
void reject_object_options(const std::string& argument, const Args& args);

// A MATERIAL or OBJECT argument for the commands that take either: an object (built-in, a mesh
// file, or a .spax of a scanned object, whose mesh carries its texels) or a flat material.
struct LoadedSurface {
  std::optional<Object> object;
  std::optional<Material> material;  // also set for a scanned object (its maps and metadata)
};
LoadedSurface load_surface(const std::string& argument, const Args& args);

}  // namespace spax::cli
