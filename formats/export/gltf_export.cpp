#include "formats/export/gltf_export.hpp"

#include <algorithm>
#include <cmath>

#include "formats/base/atomic_file.hpp"
#include "formats/export/export_maps.hpp"
#include "formats/images/image_output.hpp"
#include "formats/base/json.hpp"
#include "spax/version.hpp"
#include "spectral/rgb_space.hpp"

namespace spax {
namespace {

constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kClampToEdge = 33071;

std::uint8_t byte(double v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); }

template <typename T>
void append(std::string& bin, const std::vector<T>& values) {
  bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// The 8-bit textures (rows as ExportMaps::pixel: the image's top is the tile's high y).
struct Textures {
  std::vector<std::uint8_t> base, normal, metallic_roughness, anisotropy, specular;  // specular: RGBA
  Textures(std::size_t w, std::size_t h) : base(3 * w * h), normal(3 * w * h), metallic_roughness(3 * w * h), anisotropy(3 * w * h), specular(4 * w * h) {}
};

}  // namespace

ExportReport export_gltf(const std::filesystem::path& dir, const Material& material, const ExportOptions& options) {
  const SvbrdfWard* s = &exportable_svbrdf(material, dir, "glTF");
  const std::size_t w = s->width(), h = s->height(), n = w * h;
  AtomicFolder folder(dir);  // refuses an existing DIR before any work; nothing appears there unless all is written
  const RgbSpace& srgb = RgbSpace::by_name("srgb");
  const ExportMaps maps = export_maps(*s, options.illuminant, 1.0);  // glTF's F90 (the specular) is at most 1

  Textures tex(w, h);
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t p = maps.pixel(t % w, t / w);
    // glTF (ior 0): F = specular · (specularColor + (1 − specularColor)(1 − c)⁵) against spax's
    // ks · scale · (F0 + (1 − F0)(1 − c)⁵): specular = ks · scale (its largest channel, at most 1).
    const Eigen::Vector3d lobe = maps.scale[t] * maps.ks[t].cast<double>();
    const double specular = std::min(1.0, lobe.maxCoeff());
    const Eigen::Vector3d colour = specular > 0 ? Eigen::Vector3d((lobe * maps.f0[t] / specular).cwiseMin(1.0)) : Eigen::Vector3d::Zero();
    // glTF dims the diffuse by 1 − F; spax does not: undo it at normal incidence.
    const Eigen::Vector3d f0_gltf = specular * colour;
    for (int c = 0; c < 3; ++c) {
      tex.base[3 * p + c] = byte(srgb.encode(std::min(1.0, maps.kd[t][c] / std::max(1 - f0_gltf[c], 1e-3))));
      tex.specular[4 * p + c] = byte(srgb.encode(colour[c]));
    }
    tex.specular[4 * p + 3] = byte(specular);
    const Eigen::Vector3f& nl = s->normal[t];
    for (int c = 0; c < 3; ++c) tex.normal[3 * p + c] = byte(0.5 * (nl[c] + 1));
    // KHR_materials_anisotropy: α_b = r², α_t = r² + s² (1 − r²) along the texture's direction.
    const double ab = std::min(maps.ggx_x[t], maps.ggx_y[t]), at = std::max(maps.ggx_x[t], maps.ggx_y[t]);
    const double strength = std::sqrt(std::clamp((at - ab) / (1 - ab), 0.0, 1.0));
    const double direction = maps.phi[t] + (maps.ggx_y[t] >= maps.ggx_x[t] ? M_PI / 2 : 0.0);  // the wide axis of the Ward frame
    tex.metallic_roughness[3 * p + 0] = 255, tex.metallic_roughness[3 * p + 1] = byte(std::sqrt(ab)), tex.metallic_roughness[3 * p + 2] = 0;
    tex.anisotropy[3 * p + 0] = byte(0.5 * (std::cos(direction) + 1)), tex.anisotropy[3 * p + 1] = byte(0.5 * (std::sin(direction) + 1));
    tex.anisotropy[3 * p + 2] = byte(strength);
  }

  // The displaced grid (or the object's mesh), turned from spax's frame (z up) to glTF's (Y up):
  // a rotation, so the tangents' handedness carries over.
  GridMesh mesh = export_mesh(material, true);
  const std::size_t nv = mesh.vertices;
  auto turn = [](float* v) {
    const float y = v[1];
    v[1] = v[2], v[2] = -y;
  };
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  for (std::size_t t = 0; t < nv; ++t) {
    turn(&mesh.positions[3 * t]), turn(&mesh.normals[3 * t]), turn(&mesh.tangents[4 * t]);
    const Eigen::Vector3f q(mesh.positions[3 * t], mesh.positions[3 * t + 1], mesh.positions[3 * t + 2]);
    lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  }
  const std::vector<std::uint32_t>& indices = mesh.indices;
  const char* images[5] = {"base_colour.png", "metallic_roughness.png", "normal.png", "specular.png", "anisotropy.png"};
  std::string bin;
  const std::size_t offsets[5] = {0, 12 * nv, 24 * nv, 40 * nv, 48 * nv};
  append(bin, mesh.positions), append(bin, mesh.normals), append(bin, mesh.tangents), append(bin, mesh.uvs), append(bin, indices);

  ExportReport report = lobe_report(maps);
  report.vertices = nv, report.triangles = indices.size() / 3;
  report.files = {"material.gltf", "material.bin", images[0], images[1], images[2], images[3], images[4]};

  Json j;
  j.begin_object();
  j.key("asset").begin_object().key("version").value("2.0").key("generator").value(std::string("spax ") + SPAX_VERSION_STRING);
  j.key("extras").begin_object().key("spax").begin_object();
  j.key("material").value(material.name).key("representation").value(s->type()).key("ward_variant").value(ward_variant_name(s->variant()));
  j.key("illuminant").value(options.illuminant);
  if (material.metadata.count("approximated_from")) j.key("approximated_from").value(material.metadata.at("approximated_from"));
  j.key("colour").value("kd and ks as seen under the illuminant, white-balanced to it, in sRGB: the spectra are not in this file");
  j.key("lobe").value("each Ward lobe as the GGX lobe of a numerical fit of its cosine-weighted reflectance, with an energy scale in the specular");
  j.key("ward_to_ggx_rel_rmse_mean").value(report.lobe_rel_rmse_mean).key("ward_to_ggx_rel_rmse_max").value(report.lobe_rel_rmse_max);
  j.key("alpha_equal_rel_rmse_mean").value(report.identity_rel_rmse_mean);
  j.key("specular_over_limit_texels").value(static_cast<double>(report.over_limit));
  j.key("diffuse").value("base colour = kd / (1 − F0): glTF dims the diffuse by its Fresnel term, spax does not (exact at normal incidence)");
  j.end_object().end_object().end_object();
  j.key("extensionsUsed").begin_array().value("KHR_materials_specular").value("KHR_materials_ior").value("KHR_materials_anisotropy").end_array();
  j.key("scene").value(0);
  j.key("scenes").begin_array().begin_object().key("nodes").begin_array().value(0).end_array().end_object().end_array();
  j.key("nodes").begin_array().begin_object().key("name").value(material.name).key("mesh").value(0).end_object().end_array();
  j.key("meshes").begin_array().begin_object().key("name").value(material.mesh ? "object" : "heightfield").key("primitives").begin_array().begin_object();
  j.key("attributes").begin_object().key("POSITION").value(0).key("NORMAL").value(1).key("TANGENT").value(2).key("TEXCOORD_0").value(3).end_object();
  j.key("indices").value(4).key("material").value(0).key("mode").value(4);
  j.end_object().end_array().end_object().end_array();
  j.key("buffers").begin_array().begin_object().key("uri").value("material.bin").key("byteLength").value(static_cast<double>(bin.size())).end_object().end_array();
  j.key("bufferViews").begin_array();
  for (int v = 0; v < 5; ++v) {
    const std::size_t length = (v < 4 ? offsets[v + 1] : bin.size()) - offsets[v];
    j.begin_object().key("buffer").value(0).key("byteOffset").value(static_cast<double>(offsets[v])).key("byteLength").value(static_cast<double>(length));
    j.key("target").value(v < 4 ? kArrayBuffer : kElementArrayBuffer).end_object();
  }
  j.end_array();
  j.key("accessors").begin_array();
  const char* types[5] = {"VEC3", "VEC3", "VEC4", "VEC2", "SCALAR"};
  for (int v = 0; v < 5; ++v) {
    j.begin_object().key("bufferView").value(v).key("componentType").value(v < 4 ? kFloat : kUnsignedInt);
    j.key("count").value(static_cast<double>(v < 4 ? nv : indices.size())).key("type").value(types[v]);
    if (v == 0) {
      const double mn[3] = {lo.x(), lo.y(), lo.z()}, mx[3] = {hi.x(), hi.y(), hi.z()};
      j.key("min").numbers(mn, 3).key("max").numbers(mx, 3);
    }
    j.end_object();
  }
  j.end_array();
  j.key("images").begin_array();
  for (const char* file : images) j.begin_object().key("uri").value(file).end_object();
  j.end_array();
  j.key("samplers").begin_array().begin_object().key("magFilter").value(kLinear).key("minFilter").value(kLinearMipmapLinear);
  j.key("wrapS").value(kClampToEdge).key("wrapT").value(kClampToEdge).end_object().end_array();
  j.key("textures").begin_array();
  for (int k = 0; k < 5; ++k) j.begin_object().key("sampler").value(0).key("source").value(k).end_object();
  j.end_array();
  auto texture = [&](const char* name, int index) { j.key(name).begin_object().key("index").value(index).end_object(); };
  j.key("materials").begin_array().begin_object().key("name").value(material.name);
  j.key("pbrMetallicRoughness").begin_object();
  texture("baseColorTexture", 0);
  j.key("metallicFactor").value(1.0).key("roughnessFactor").value(1.0);  // the texture's B (metallic) is 0 everywhere
  texture("metallicRoughnessTexture", 1);
  j.end_object();
  texture("normalTexture", 2);
  j.key("extensions").begin_object();
  j.key("KHR_materials_specular").begin_object().key("specularFactor").value(1.0);
  texture("specularTexture", 3);
  const double white[3] = {1, 1, 1};
  j.key("specularColorFactor").numbers(white, 3);
  texture("specularColorTexture", 3);
  j.end_object();
  j.key("KHR_materials_ior").begin_object().key("ior").value(0.0).end_object();  // F0 is the specular colour itself
  j.key("KHR_materials_anisotropy").begin_object().key("anisotropyStrength").value(1.0).key("anisotropyRotation").value(0.0);
  texture("anisotropyTexture", 4);
  j.end_object();
  j.end_object();
  j.end_object().end_array();
  j.end_object();

  const std::filesystem::path& work = folder.path();
  write_file_atomically(work / "material.bin", bin);
  write_file_atomically(work / "material.gltf", j.str() + "\n");
  write_png(work / images[0], w, h, tex.base);
  write_png(work / images[1], w, h, tex.metallic_roughness);
  write_png(work / images[2], w, h, tex.normal);
  write_png_rgba(work / images[3], w, h, tex.specular);
  write_png(work / images[4], w, h, tex.anisotropy);
  folder.commit();
  return report;
}

}  // namespace spax
