#include "formats/export/mtlx_export.hpp"

#include "formats/base/atomic_file.hpp"
#include "formats/base/xml_writer.hpp"
#include "spax/version.hpp"

namespace spax {

ExportReport export_mtlx(const std::filesystem::path& dir, const Material& material, const ExportOptions& options) {
  const SvbrdfWard& s = exportable_svbrdf(material, dir, "MaterialX");
  AtomicFolder folder(dir);
  const std::filesystem::path& work = folder.path();
  const ExportMaps maps = export_maps(s, options.illuminant);

  // Textures: colours linear Rec.709; vectors encoded as MaterialX's normalmap expects (v/2 + 1/2).
  write_colour_exr(work / "kd.exr", maps, [&](std::size_t t) { return maps.kd[t]; });
  write_colour_exr(work / "color0.exr", maps, [&](std::size_t t) { return Eigen::Vector3f(maps.scale[t] * maps.f0[t] * maps.ks[t]); });
  write_colour_exr(work / "color90.exr", maps, [&](std::size_t t) { return Eigen::Vector3f(maps.scale[t] * maps.ks[t]); });
  write_texture_exr(work / "roughness.exr", maps, {"R", "G"}, [&](std::size_t t, float* o) { o[0] = maps.ggx_x[t], o[1] = maps.ggx_y[t]; });
  write_normal_map_exr(work / "normal.exr", maps);
  write_colour_exr(work / "tangent.exr", maps, [&](std::size_t t) { return Eigen::Vector3f(0.5f * maps.tangent[t].array() + 0.5f); });
  const Heightfield& hf = material.heightfield;
  write_scalar_exr(work / "height.exr", maps, [&](std::size_t t) { return hf.heights()[t]; });

  XmlWriter x("materialx", {{"version", "1.38"}, {"colorspace", "lin_rec709"}});
  const auto root = x.root();
  x.comment(root, " spax " SPAX_VERSION_STRING " export of '" + material.name + "' (" + ward_variant_name(s.variant()) + "). Exact: spax's Schlick Fresnel " +
                      "(generalized_schlick_bsdf, exponent 5), the Lambert diffuse (Oren-Nayar at roughness 0), the fitted shading normals and the " +
                      "Ward frame's axes (tangent.exr). Approximate: colours are kd and ks under " + options.illuminant +
                      " in linear Rec.709 (the spectra are not here); each Ward lobe is the GGX lobe of a numerical fit, scale folded into " +
                      "color0 and color90 (relative RMSE " + std::to_string(maps.lobe_error_mean) + " mean, " + std::to_string(maps.lobe_error_max) +
                      " max); layer dims the diffuse by the specular's albedo where spax adds the two. Displacement: height.exr in mm, scale 0.001 " +
                      "to metres, on a plane of " + std::to_string(hf.extent_x()) + " x " + std::to_string(hf.extent_y()) + " mm with UVs (0,0) at its " +
                      "lower-left corner." + approximation_note(material) + " ");
  const auto graph = x.element(root, "nodegraph", {{"name", "NG_spax_maps"}});
  auto image = [&](const std::string& name, const std::string& type, const std::string& file) {
    const auto node = x.element(graph, "image", {{"name", name}, {"type", type}});
    x.element(node, "input", {{"name", "file"}, {"type", "filename"}, {"value", file}});
    x.element(node, "input", {{"name", "uaddressmode"}, {"type", "string"}, {"value", "clamp"}});
    x.element(node, "input", {{"name", "vaddressmode"}, {"type", "string"}, {"value", "clamp"}});
  };
  image("kd", "color3", "kd.exr"), image("color0", "color3", "color0.exr"), image("color90", "color3", "color90.exr");
  image("roughness", "vector2", "roughness.exr"), image("normal_encoded", "vector3", "normal.exr"), image("tangent_encoded", "vector3", "tangent.exr");
  image("height", "float", "height.exr");
  for (const char* v : {"normal", "tangent"}) {
    const auto node = x.element(graph, "normalmap", {{"name", std::string(v) + "_world"}, {"type", "vector3"}});
    x.element(node, "input", {{"name", "in"}, {"type", "vector3"}, {"nodename", std::string(v) + "_encoded"}});
  }
  const std::vector<std::pair<std::string, std::string>> outputs = {{"kd", "color3"},      {"color0", "color3"},       {"color90", "color3"}, {"roughness", "vector2"},
                                                                    {"normal_world", "vector3"}, {"tangent_world", "vector3"}, {"height", "float"}};
  for (const auto& [node, type] : outputs) x.element(graph, "output", {{"name", node + "_out"}, {"type", type}, {"nodename", node}});
  auto from_graph = [&](XmlWriter::Node node, const std::string& input, const std::string& type, const std::string& output) {
    x.element(node, "input", {{"name", input}, {"type", type}, {"nodegraph", "NG_spax_maps"}, {"output", output + "_out"}});
  };
  const auto diffuse = x.element(root, "oren_nayar_diffuse_bsdf", {{"name", "diffuse"}, {"type", "BSDF"}});
  from_graph(diffuse, "color", "color3", "kd");
  x.element(diffuse, "input", {{"name", "roughness"}, {"type", "float"}, {"value", "0"}});
  from_graph(diffuse, "normal", "vector3", "normal_world");
  const auto specular = x.element(root, "generalized_schlick_bsdf", {{"name", "specular"}, {"type", "BSDF"}});
  from_graph(specular, "color0", "color3", "color0");
  from_graph(specular, "color90", "color3", "color90");
  x.element(specular, "input", {{"name", "exponent"}, {"type", "float"}, {"value", "5"}});
  from_graph(specular, "roughness", "vector2", "roughness");
  from_graph(specular, "normal", "vector3", "normal_world");
  from_graph(specular, "tangent", "vector3", "tangent_world");
  x.element(specular, "input", {{"name", "distribution"}, {"type", "string"}, {"value", "ggx"}});
  const auto layer = x.element(root, "layer", {{"name", "lobes"}, {"type", "BSDF"}});
  x.element(layer, "input", {{"name", "top"}, {"type", "BSDF"}, {"nodename", "specular"}});
  x.element(layer, "input", {{"name", "base"}, {"type", "BSDF"}, {"nodename", "diffuse"}});
  const auto surface = x.element(root, "surface", {{"name", "surface"}, {"type", "surfaceshader"}});
  x.element(surface, "input", {{"name", "bsdf"}, {"type", "BSDF"}, {"nodename", "lobes"}});
  const auto displacement = x.element(root, "displacement", {{"name", "relief"}, {"type", "displacementshader"}});
  from_graph(displacement, "displacement", "float", "height");
  x.element(displacement, "input", {{"name", "scale"}, {"type", "float"}, {"value", "0.001"}});
  const auto mat = x.element(root, "surfacematerial", {{"name", "M_spax"}, {"type", "material"}});
  x.element(mat, "input", {{"name", "surfaceshader"}, {"type", "surfaceshader"}, {"nodename", "surface"}});
  x.element(mat, "input", {{"name", "displacementshader"}, {"type", "displacementshader"}, {"nodename", "relief"}});
  write_file_atomically(work / "material.mtlx", x.str());
  folder.commit();

  ExportReport report = lobe_report(maps);
  report.files = {"material.mtlx", "kd.exr", "color0.exr", "color90.exr", "roughness.exr", "normal.exr", "tangent.exr", "height.exr"};
  return report;
}

}  // namespace spax
