#include "formats/export/pbrt_export.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "formats/base/atomic_file.hpp"
#include "spax/version.hpp"

namespace spax {
namespace {

constexpr float kMetallicF0 = 0.5f;  // F0 at or above: a conductor (metals' F0 are 0.5–0.95, dielectrics' 0.02–0.1)

}  // namespace

ExportReport export_pbrt(const std::filesystem::path& dir, const Material& material, const ExportOptions& options) {
  const SvbrdfWard& s = exportable_svbrdf(material, dir, "pbrt-v4");
  AtomicFolder folder(dir);
  const std::filesystem::path& work = folder.path();
  const ExportMaps maps = export_maps(s, options.illuminant, 1.0);  // pbrt's conductor reflectance is at most 1
  const std::size_t n = maps.kd.size();
  std::vector<float> metal(n);
  for (std::size_t t = 0; t < n; ++t) metal[t] = maps.f0[t] >= kMetallicF0 ? 1.0f : 0.0f;
  write_colour_exr(work / "kd.exr", maps, [&](std::size_t t) { return Eigen::Vector3f(maps.kd[t].cwiseMin(1.0f)); });
  write_colour_exr(work / "conductor.exr", maps, [&](std::size_t t) { return Eigen::Vector3f((maps.scale[t] * maps.f0[t] * maps.ks[t]).cwiseMin(1.0f)); });
  write_scalar_exr(work / "metal.exr", maps, [&](std::size_t t) { return metal[t]; });
  // The coating's IOR from F0 = ((η − 1)/(η + 1))² (dielectric texels; the conductors' is unused).
  write_scalar_exr(work / "eta.exr", maps, [&](std::size_t t) {
    const double r = std::sqrt(std::clamp<double>(maps.f0[t], 1e-4, kMetallicF0));
    return static_cast<float>((1 + r) / (1 - r));
  });
  write_scalar_exr(work / "alpha_u.exr", maps, [&](std::size_t t) { return static_cast<float>(axis_aligned_alpha(maps.ggx_x[t], maps.ggx_y[t], maps.phi[t]).first); });
  write_scalar_exr(work / "alpha_v.exr", maps, [&](std::size_t t) { return static_cast<float>(axis_aligned_alpha(maps.ggx_x[t], maps.ggx_y[t], maps.phi[t]).second); });
  write_normal_map_exr(work / "normal.exr", maps);
  write_mesh_ply(work, material);

  std::ostringstream p;
  p.precision(6);
  p << "# spax " SPAX_VERSION_STRING " export of '" << material.name << "' for pbrt-v4: Include it in a scene (it names the material \"spax\" and adds the shape).\n"
    << "# Exact: the displaced mesh (mesh.ply, metres, z up), the Lambert diffuse colour, the fitted shading normals (normal.exr, tangent space along u).\n"
    << "# Approximate: pbrt has Trowbridge-Reitz (GGX) only, so each " << ward_variant_name(s.variant()) << " Ward lobe is the GGX lobe of a numerical\n"
    << "#   fit (relative RMSE " << maps.lobe_error_mean << " mean, " << maps.lobe_error_max << " max; " << maps.identity_error_mean << " with alpha_GGX = alpha_Ward);\n"
    << "#   lobe axes follow the mesh's u and v, so a lobe turned by phi becomes the one with its widths along u and v;\n"
    << "#   texels with F0 >= " << kMetallicF0 << " are conductors with reflectance ks * F0 (pbrt derives its Fresnel from it), the rest coateddiffuse\n"
    << "#   with the coating's eta from F0 (eta.exr), which scatters inside the coating where spax adds the two lobes, and has no ks;\n"
    << "#   colours are kd and ks under " << options.illuminant << " in linear sRGB (RGB image textures; the spectra are not here).\n";
  if (const std::string note = approximation_note(material); !note.empty()) p << "#" << note << "\n";
  for (const char* name : {"kd", "conductor"})
    p << "Texture \"spax_" << name << "\" \"spectrum\" \"imagemap\" \"string filename\" \"" << name << ".exr\" \"string wrap\" \"clamp\"\n";
  for (const char* name : {"metal", "eta", "alpha_u", "alpha_v"})
    p << "Texture \"spax_" << name << "\" \"float\" \"imagemap\" \"string filename\" \"" << name << ".exr\" \"string wrap\" \"clamp\"\n";
  p << "MakeNamedMaterial \"spax_dielectric\" \"string type\" \"coateddiffuse\" \"texture reflectance\" \"spax_kd\" \"texture uroughness\" \"spax_alpha_u\"\n"
    << "  \"texture vroughness\" \"spax_alpha_v\" \"bool remaproughness\" false \"texture eta\" \"spax_eta\" \"string normalmap\" \"normal.exr\"\n"
    << "MakeNamedMaterial \"spax_conductor\" \"string type\" \"conductor\" \"texture reflectance\" \"spax_conductor\" \"texture uroughness\" \"spax_alpha_u\"\n"
    << "  \"texture vroughness\" \"spax_alpha_v\" \"bool remaproughness\" false \"string normalmap\" \"normal.exr\"\n"
    << "MakeNamedMaterial \"spax\" \"string type\" \"mix\" \"string materials\" [ \"spax_dielectric\" \"spax_conductor\" ] \"texture amount\" \"spax_metal\"\n"
    << "AttributeBegin\n  NamedMaterial \"spax\"\n  Shape \"plymesh\" \"string filename\" \"mesh.ply\"\nAttributeEnd\n";
  write_file_atomically(work / "material.pbrt", p.str());
  folder.commit();
  ExportReport r = lobe_report(maps);
  r.vertices = n, r.triangles = 2 * (maps.width - 1) * (maps.height - 1);
  r.files = {"material.pbrt", "mesh.ply", "kd.exr", "conductor.exr", "metal.exr", "eta.exr", "alpha_u.exr", "alpha_v.exr", "normal.exr"};
  return r;
}

}  // namespace spax
