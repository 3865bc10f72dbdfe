#include "cli/object_source.hpp"

#include <algorithm>

#include "cli/material_source.hpp"
#include "cli/number_arguments.hpp"
#include "cli/spectrum_source.hpp"
#include "formats/geometry/mesh_file.hpp"
#include "render/material/builtin_objects.hpp"
#include "render/material/region_models.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kMeshExtensions[] = {".ply", ".obj", ".glb", ".gltf", ".stl", ".off", ".fbx", ".dae", ".3ds"};

std::string lower_extension(const std::string& argument) {
  std::string e = std::filesystem::path(argument).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

double mm_per_unit(const std::string& text) {
  if (text == "mm") return 1;
  if (text == "cm") return 10;
  if (text == "m") return 1000;
  if (text == "in") return 25.4;
  throw InputError("--mesh-units '" + text + "': use mm, cm, m or in");
}

}  // namespace

const char kObjectSourceHelp[] =
    "\nOBJECT (a whole object instead of a flat MATERIAL) is builtin:vase, builtin:sphere or builtin:tile-mesh\n"
    "(--resolution N: segments around, or the tile's samples per side), or a mesh file (.ply, .obj, .glb,\n"
    ".gltf, .stl, .off, read by assimp). A mesh is placed with its base on z = 0, centred on the z axis;\n"
    "--mesh-units mm|cm|m|in (default mm; glTF: m), --mesh-size MM (its largest side), --mesh-up y|z (default\n"
    "z; glTF: y). Its regions are the file's materials, each a grey glaze unless --assign REGION=MODEL[,...]\n"
    "(REGION a material name of the file, or all) gives one of: glaze-grey, glaze-white, glaze-cobalt,\n"
    "glaze-celadon, glaze-yellow, brushed-brass, terracotta, matte-white; MODEL:FILE[#NAME] gives the model\n"
    "a measured diffuse reflectance from a spectra file (CSV or CGATS, 0..1).\n";

bool is_object_argument(const std::string& argument) {
  if (argument.starts_with("builtin:")) {
    const auto names = builtin_object_names();
    return std::find(names.begin(), names.end(), argument.substr(8)) != names.end();
  }
  const std::string e = lower_extension(argument);
  return std::any_of(std::begin(kMeshExtensions), std::end(kMeshExtensions), [&](const char* x) { return e == x; });
}

std::vector<OptionSpec> object_options() { return {{"--mesh-units", true}, {"--mesh-size", true}, {"--mesh-up", true}, {"--assign", true}}; }

void reject_object_options(const std::string& argument, const Args& args) {
  for (const OptionSpec& o : object_options())
    if (args.get(o.name)) throw InputError(o.name + " applies to objects (a mesh or builtin:vase), not to " + argument);
}

Object load_object(const std::string& argument, const Args& args, const std::string& resolution_option) {
  Object object;
  if (argument.starts_with("builtin:")) {
    for (const char* option : {"--mesh-units", "--mesh-size", "--mesh-up"})
      if (args.get(option)) throw InputError(std::string(option) + " applies to mesh files, not to " + argument);
    BuiltinObjectOptions options;
    if (auto r = args.get(resolution_option)) options.resolution = parse_count(*r, resolution_option);
    if (resolution_option == "--resolution")
      if (auto s = args.get("--seed")) options.seed = parse_count(*s, "--seed");
    object = builtin_object(argument.substr(8), options);
  } else {
    if (args.get(resolution_option)) throw InputError(resolution_option + " applies to built-in objects, not to " + argument);
    if (resolution_option == "--resolution" && args.get("--seed")) throw InputError("--seed applies to built-in objects, not to " + argument);
    MeshReadOptions options;
    if (auto u = args.get("--mesh-units")) options.mm_per_unit = mm_per_unit(*u);
    if (auto s = args.get("--mesh-size")) {
      const double mm = parse_real(*s, "--mesh-size");
      if (!(mm > 0)) throw InputError("--mesh-size " + *s + ": the size must be positive (mm)");
      options.size_mm = mm;
    }
    if (auto up = args.get("--mesh-up")) {
      if (*up != "y" && *up != "z") throw InputError("--mesh-up '" + *up + "': use y or z");
      options.up = (*up)[0];
    }
    MeshFile file = read_mesh(argument, options);
    object.name = std::filesystem::path(argument).filename().string();
    object.region_names = file.region_names;
    object.mesh = std::make_shared<TriangleMesh>(std::move(file.mesh));
    object.metadata = {{"source", argument}};
    std::vector<const RegionModel*> models(object.region_names.size(), &region_model("glaze-grey"));
    object.appearance = per_region_appearance(models);
  }
  if (auto assign = args.get("--assign")) {
    const auto* current = dynamic_cast<const SvbrdfWard*>(object.appearance.get());
    if (object.texels != Object::Texels::PerRegion || !current) throw InputError("--assign: " + argument + " has a texture, not per-region models");
    auto next = std::make_shared<SvbrdfWard>(*current);  // regions not named keep their model
    for (const std::string& item : split_list(*assign)) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos) throw InputError("--assign '" + item + "': use REGION=MODEL");
      const std::string region = item.substr(0, eq);
      // MODEL or MODEL:SPECTRUM, the model's diffuse colour then the measured reflectance.
      std::string name = item.substr(eq + 1), spectrum;
      if (const auto colon = name.find(':'); colon != std::string::npos) spectrum = name.substr(colon + 1), name = name.substr(0, colon);
      const auto model = per_region_appearance({&region_model(name)});
      if (!spectrum.empty()) {
        const SampledSpectrum r = reflectance_from_argument(spectrum);
        const WavelengthGrid& grid = model->grid();
        for (std::size_t k = 0; k < grid.count; ++k) {
          const double v = r.at(grid[k], Extrapolation::Clamp);
          if (!(v >= 0 && v <= 1)) throw InputError("--assign " + item + ": the reflectance is " + format_number(v) + " at " + format_number(grid[k]) + " nm, outside [0, 1]");
          model->kd[k] = static_cast<float>(v);
        }
      }
      bool found = false;
      for (std::size_t r = 0; r < object.region_names.size(); ++r)
        if (region == "all" || object.region_names[r] == region) copy_texel(*model, 0, *next, r), found = true;
      if (!found) {
        std::string names;
        for (const std::string& n : object.region_names) names += (names.empty() ? "" : ", ") + n;
        throw InputError("--assign " + item + ": " + argument + " has no region '" + region + "' (its regions: " + names + ")");
      }
    }
    object.appearance = next;
  }
  return object;
}

LoadedSurface load_surface(const std::string& argument, const Args& args) {
  LoadedSurface s;
  if (is_object_argument(argument)) {
    s.object = load_object(argument, args);
    return s;
  }
  reject_object_options(argument, args);
  s.material = load_material(argument, args);
  if (s.material->mesh) s.object = object_of(*s.material);
  return s;
}

}  // namespace spax::cli
