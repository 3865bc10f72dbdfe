// `spax material`, `spax info`, `spax convert`: writing, inspecting and re-encoding .spax files.
#include <cstdio>
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/material_source.hpp"
#include "cli/number_arguments.hpp"
#include "formats/material/exr_maps.hpp"
#include "formats/base/json.hpp"
#include "formats/material/spax_container.hpp"
#include "formats/measured/bonn_btf.hpp"
#include "formats/measured/bonn_btf_material.hpp"
#include "formats/material/spax_material.hpp"
#include "spectral/error.hpp"

namespace spax::cli {
namespace {

const char* kMaterialHelp =
    "usage: spax material builtin:tile|builtin:chart [--resolution N] [--seed S] [--spectra FILE] [--half] [--level N] [--tile N] -o OUT.spax\n\n"
    "Writes a built-in material as a .spax file (docs/format.md). --half stores the appearance maps\n"
    "as f16; --level is the Zstandard level (1..19, default 9); --tile the side of a map's tiles\n"
    "(16..65536, default 256), each a chunk read on its own.\n";
const char* kInfoHelp =
    "usage: spax info FILE.spax [--json]\n\n"
    "Representations, grid, maps (shape, dtype, compressed size), checksum status of every chunk, provenance.\n";
const char* kConvertHelp =
    "usage: spax convert IN OUT [--half] [--level N] [--tile N]\n\n"
    "IN: a .spax file, a folder of EXR maps, a Bonn BTF file (.btf: DFMF !DFMF08FCR or FMF !FMF12FCER),\n"
    "or builtin:tile / builtin:chart. OUT: a .spax file (re-encoded: --half for f16 maps, --level for\n"
    "Zstandard, --tile for the tiles' side), a Bonn DFMF .btf (of a BTF material; --half for half factors; spax keeps the grid,\n"
    "the channels' spectra and the heightfield in its header XML), or a new folder of EXR maps (kd.exr\n"
    "and ks.exr as spectral EXR with RGB previews, alpha, phi, f0, normal, height in mm, regions, a\n"
    "scan's auxiliary maps, and material.xml describing them).\n";

SpaxWriteOptions write_options(const Args& args) {
  SpaxWriteOptions o;
  o.half = args.flag("--half");
  if (auto l = args.get("--level")) o.level = static_cast<int>(parse_count(*l, "--level"));
  if (o.level < 1 || o.level > 19) throw InputError("--level " + std::to_string(o.level) + ": Zstandard levels are 1..19");
  if (auto t = args.get("--tile")) {
    const std::size_t tile = parse_count(*t, "--tile");
    if (tile < 16 || tile > 65536) throw InputError("--tile " + *t + ": give 16 to 65536 texels");
    o.tile = static_cast<std::uint32_t>(tile);
  }
  return o;
}

void require_spax_extension(const std::string& path, const std::string& command) {
  if (!path.ends_with(".spax")) throw InputError(command + ": " + path + ": the output must end in .spax");
}

}  // namespace

int run_material(const std::vector<std::string>& argv) {
  std::vector<OptionSpec> specs = {{"--half", false}, {"--level", true}, {"--tile", true}, output_option("-o", OutputKind::File)};
  for (const auto& s : material_options()) specs.push_back(s);
  const Args args(argv, 2, specs, "spax material");
  if (args.help()) return std::cout << kMaterialHelp, 0;
  if (args.positional().size() != 1 || !args.positional()[0].starts_with("builtin:"))
    throw InputError("spax material: give one built-in material, builtin:tile or builtin:chart (see --help)");
  const std::string out = args.required("-o");
  require_spax_extension(out, "spax material");
  const SpaxWriteOptions options = write_options(args);
  write_spax(out, load_material(args.positional()[0], args), options);
  return 0;
}

int run_convert(const std::vector<std::string>& argv) {
  std::vector<OptionSpec> specs = {{"--half", false}, {"--level", true}, {"--tile", true}};
  for (const auto& s : material_options()) specs.push_back(s);
  const Args args(argv, 2, specs, "spax convert");
  if (args.help()) return std::cout << kConvertHelp << kMaterialSourceHelp, 0;
  if (args.positional().size() != 2) throw InputError("spax convert: give IN and OUT (see --help)");
  const std::string& out = args.positional()[1];
  check_output(out, out.ends_with(".spax") || out.ends_with(".btf") ? OutputKind::File : OutputKind::NewFolder);
  const SpaxWriteOptions options = write_options(args);
  const Material material = load_material(args.positional()[0], args);
  if (!out.ends_with(".spax")) require_flat(material, args.positional()[0], out.ends_with(".btf") ? "spax convert to a Bonn BTF" : "spax convert to EXR maps");
  if (out.ends_with(".spax")) write_spax(out, material, options);
  else if (out.ends_with(".btf")) write_bonn_dfmf(out, bonn_from_material(material, out), options.half);
  else export_exr_maps(out, material, options.half);
  return 0;
}

int run_info(const std::vector<std::string>& argv) {
  const Args args(argv, 2, {{"--json", false}}, "spax info");
  if (args.help()) return std::cout << kInfoHelp, 0;
  if (args.positional().size() != 1) throw InputError("spax info: give one .spax file (see --help)");
  const std::string path = args.positional()[0];
  const SpaxReader reader(path);
  const XmlNode& material = *reader.manifest().child("material");
  std::vector<bool> intact(reader.chunks().size());
  std::size_t damaged = 0;
  for (std::uint32_t c = 0; c < intact.size(); ++c) damaged += !(intact[c] = reader.chunk_intact(c));

  auto attr = [](const XmlNode* node, const char* key) -> std::string {
    const std::string* v = node ? node->attribute(key) : nullptr;
    return v ? *v : "";
  };
  Json j;
  j.begin_object().key("file").value(path).key("version").value(std::to_string(reader.major()) + "." + std::to_string(reader.minor()));
  j.key("bytes").value(static_cast<double>(reader.file_size())).key("material").value(attr(&material, "name"));
  j.key("size_mm").begin_array().value(attr(&material, "width_mm")).value(attr(&material, "height_mm")).end_array();
  const XmlNode* grid = material.child("grid");
  j.key("grid").begin_object().key("start_nm").value(attr(grid, "start_nm")).key("step_nm").value(attr(grid, "step_nm"));
  j.key("count").value(attr(grid, "count")).end_object();
  j.key("representations").begin_array();
  for (const XmlNode* rep : material.children_named("representation")) {
    j.begin_object().key("type").value(attr(rep, "type"));
    for (const auto& part : rep->children) {
      j.key(part.name).begin_object();
      for (const auto& [k, v] : part.attributes) j.key(k).value(v);
      j.end_object();
    }
    j.end_object();
  }
  j.end_array();
  if (const XmlNode* mesh = material.child("mesh")) j.key("mesh").begin_object().key("vertices").value(attr(mesh, "vertices")).key("faces").value(attr(mesh, "faces")).end_object();
  j.key("maps").begin_array();
  std::string text = path + ": .spax " + std::to_string(reader.major()) + "." + std::to_string(reader.minor()) + ", " +
                     std::to_string(reader.file_size()) + " bytes, material " + attr(&material, "name") + " (" +
                     attr(&material, "width_mm") + " x " + attr(&material, "height_mm") + " mm), grid " + attr(grid, "start_nm") +
                     " nm + " + attr(grid, "step_nm") + " nm x " + attr(grid, "count") + "\n";
  for (const XmlNode* rep : material.children_named("representation")) {
    text += "  representation " + attr(rep, "type") + ":";
    if (!attr(rep, "colour_model").empty()) text += " colour_model=" + attr(rep, "colour_model") + " cosine=" + attr(rep, "cosine");
    for (const auto& part : rep->children) {
      text.append(" ").append(part.name).append("=").append(attr(&part, part.name == "channel" ? "name" : "model"));
      if (!attr(&part, "variant").empty()) text.append("/").append(attr(&part, "variant"));
      for (const char* key : {"fresnel", "anisotropic"})
        if (!attr(&part, key).empty()) text.append(" ").append(key).append("=").append(attr(&part, key));
    }
    text += "\n";
  }
  if (const XmlNode* mesh = material.child("mesh"))
    text += "  object: a mesh of " + attr(mesh, "vertices") + " vertices and " + attr(mesh, "faces") + " faces, its texels over UVs\n";
  text += "  maps:\n";
  for (const MapInfo& m : reader.maps()) {
    std::uint64_t stored = 0, raw = 0;
    bool ok = true;
    for (std::uint32_t c : m.chunks) stored += reader.chunks()[c].stored, raw += reader.chunks()[c].raw, ok = ok && intact[c];
    j.begin_object().key("name").value(m.name).key("dtype").value(dtype_name(m.dtype));
    j.key("shape").begin_array().value(static_cast<double>(m.height)).value(static_cast<double>(m.width)).value(static_cast<double>(m.channels)).end_array();
    j.key("tiles").value(static_cast<double>(m.chunks.size())).key("compressed_bytes").value(static_cast<double>(stored));
    j.key("raw_bytes").value(static_cast<double>(raw)).key("checksums_ok").value(ok).key("meaning").value(m.meaning).end_object();
    char line[256];
    std::snprintf(line, sizeof line, "    %-8s %-4s %5u x %-5u x %-4u %4zu tiles %12llu bytes (%.2f of raw)  %s\n", m.name.c_str(),
                  dtype_name(m.dtype).c_str(), m.width, m.height, m.channels, m.chunks.size(), static_cast<unsigned long long>(stored),
                  raw ? static_cast<double>(stored) / static_cast<double>(raw) : 0.0, ok ? "ok" : "DAMAGED");
    text += line;
  }
  j.end_array().key("chunks").value(static_cast<double>(intact.size())).key("damaged_chunks").value(static_cast<double>(damaged));
  j.key("provenance").begin_object();
  text += "  provenance:\n";
  if (const XmlNode* p = material.child("provenance"))
    for (const XmlNode* e : p->children_named("entry")) {
      j.key(attr(e, "key")).value(attr(e, "value"));
      text += "    " + attr(e, "key") + ": " + attr(e, "value") + "\n";
    }
  j.end_object().end_object();
  text += "  checksums: " + (damaged ? std::to_string(damaged) + " of " + std::to_string(intact.size()) + " chunks DAMAGED" : "all " + std::to_string(intact.size()) + " chunks ok") + "\n";
  std::cout << (args.flag("--json") ? j.str() + "\n" : text);
  if (damaged) std::cerr << "spax: error: " << path << ": " << damaged << " damaged chunk(s)\n";
  return damaged ? 2 : 0;
}

}  // namespace spax::cli
