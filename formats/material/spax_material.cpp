#include "formats/material/spax_material.hpp"

#include <Imath/half.h>

#include <charconv>
#include <cmath>
#include <cstring>

#include "formats/material/spax_container.hpp"
#include "formats/base/text_lines.hpp"
#include "render/material/btf_representation.hpp"
#include "render/material/dichromatic.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spax/version.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

constexpr std::uint32_t kMeshRowLength = 1024;  // an object's mesh arrays: columns per map row

// Texel-major float channels → tile bytes of the chosen dtype.
std::vector<std::uint8_t> float_tile(const float* data, std::size_t width, std::size_t channels, const MapInfo& m,
                                     std::uint32_t tx, std::uint32_t ty) {
  const std::size_t tw = m.tile_width(tx), th = m.tile_height(ty);
  std::vector<std::uint8_t> out(m.tile_bytes(tx, ty));
  std::size_t k = 0;
  for (std::size_t y = 0; y < th; ++y)
    for (std::size_t x = 0; x < tw; ++x) {
      const float* p = data + ((ty * std::size_t(m.tile) + y) * width + tx * std::size_t(m.tile) + x) * channels;
      for (std::size_t c = 0; c < channels; ++c) {
        if (m.dtype == Dtype::F16) {
          const std::uint16_t bits = Imath::half(p[c]).bits();
          std::memcpy(&out[k], &bits, 2), k += 2;
        } else {
          std::memcpy(&out[k], &p[c], 4), k += 4;
        }
      }
    }
  return out;
}

// A float map (f32 or f16), decoded tile by tile straight into its place.
BigBuffer<float> read_floats(const SpaxReader& reader, const MapInfo& m) {
  BigBuffer<float> out(std::size_t(m.width) * m.height * m.channels);
  reader.read_tiles(m, [&](std::uint32_t tx, std::uint32_t ty, std::span<const std::uint8_t> tile) {
    const std::size_t row = std::size_t(m.tile_width(tx)) * m.channels;
    for (std::size_t y = 0; y < m.tile_height(ty); ++y) {
      float* dst = &out[((ty * std::size_t(m.tile) + y) * m.width + tx * std::size_t(m.tile)) * m.channels];
      const std::uint8_t* src = tile.data() + y * row * dtype_size(m.dtype);
      if (m.dtype == Dtype::F32) {
        std::memcpy(dst, src, row * 4);
      } else {
        for (std::size_t i = 0; i < row; ++i) {
          std::uint16_t bits;
          std::memcpy(&bits, src + 2 * i, 2);
          Imath::half h;
          h.setBits(bits);
          dst[i] = static_cast<float>(h);
        }
      }
    }
  });
  return out;
}

// The manifest's errors name the file, the line and the element.
InputError manifest_error(const std::string& source, const XmlNode& node, const std::string& problem) {
  return InputError(source + ": manifest line " + std::to_string(node.line) + ": <" + node.name + ">: " + problem);
}
const std::string& required_attribute(const std::string& source, const XmlNode& node, const char* key) {
  if (const std::string* v = node.attribute(key)) return *v;
  throw manifest_error(source, node, std::string("missing attribute '") + key + "'");
}

// A map that must have this shape, as floats.
BigBuffer<float> read_array(const SpaxReader& reader, const std::string& name, std::uint32_t width, std::uint32_t height, std::uint32_t channels,
                            const std::string& source) {
  const MapInfo& m = reader.map(name);
  if (m.width != width || m.height != height || m.channels != channels || (m.dtype != Dtype::F32 && m.dtype != Dtype::F16))
    throw InputError(source + ": map '" + name + "' is " + std::to_string(m.width) + "x" + std::to_string(m.height) + "x" + std::to_string(m.channels) + " " +
                     dtype_name(m.dtype) + "; expected " + std::to_string(width) + "x" + std::to_string(height) + "x" + std::to_string(channels) +
                     " f32 or f16");
  return read_floats(reader, m);
}

std::shared_ptr<const Representation> read_btf_representation(const SpaxReader& reader, const XmlNode& rep, const WavelengthGrid& grid, std::uint32_t w,
                                                              std::uint32_t h, const std::string& source) {
  auto fail = [&](const XmlNode& node, const std::string& problem) { return manifest_error(source, node, problem); };
  auto required = [&](const XmlNode& node, const char* key) -> const std::string& { return required_attribute(source, node, key); };
  DfmfBtf b;
  b.width = w, b.height = h;
  const std::string& model = required(rep, "colour_model");
  int parsed = 0;
  auto [end, ec] = std::from_chars(model.data(), model.data() + model.size(), parsed);
  if (ec != std::errc() || end != model.data() + model.size()) throw fail(rep, "colour_model '" + model + "' is not an integer");
  b.colour_model = parsed;
  const std::string& cosine = required(rep, "cosine");
  if (cosine != "yes" && cosine != "no") throw fail(rep, "cosine must be yes or no");
  b.cosine_in_data = cosine == "yes";
  auto directions = [&](const char* key) {
    const MapInfo& m = reader.map(required(rep, key));
    const BigBuffer<float> d = read_array(reader, m.name, m.width, 1, 2, source);
    std::vector<BtfDirection> out(m.width);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {d[2 * i], d[2 * i + 1]};
    return out;
  };
  b.views = directions("views"), b.lights = directions("lights");
  const std::vector<const XmlNode*> channels = rep.children_named("channel");
  if (channels.empty()) throw fail(rep, "no <channel>");
  const auto n = static_cast<std::uint32_t>(channels.size()), rows = static_cast<std::uint32_t>(b.views.size() * b.lights.size());
  const BigBuffer<float> basis = read_array(reader, required(rep, "basis"), static_cast<std::uint32_t>(grid.count), n, 1, source);
  for (const XmlNode* c : channels) {
    b.channel_names.push_back(required(*c, "name"));
    const MapInfo& s = reader.map(required(*c, "s"));
    const std::uint32_t k = s.width;
    const BigBuffer<float> sv = read_array(reader, s.name, k, 1, 1, source), u = read_array(reader, required(*c, "u"), k, rows, 1, source),
                           sxv = read_array(reader, required(*c, "sxv"), w, h, k, source);
    DfmfChannel f;
    f.S = Eigen::Map<const Eigen::VectorXf>(sv.data(), k);
    f.U = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(u.data(), rows, k);
    f.SxV = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(sxv.data(), std::size_t(w) * h, k);
    b.channels.push_back(std::move(f));
  }
  try {
    return std::make_shared<BtfDfmfRepresentation>(std::move(b), grid, Eigen::Map<const Eigen::MatrixXf>(basis.data(), grid.count, n));
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

// An object's mesh (<mesh>, format 1.1), checked as any mesh is (validate_mesh) and its UVs
// inside the texture.
TriangleMesh read_mesh(const SpaxReader& reader, const XmlNode& node, std::uint32_t w, std::uint32_t h, const std::string& source) {
  auto count = [&](const char* key) {
    const std::string& text = required_attribute(source, node, key);
    std::size_t v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || v == 0 || v > (std::size_t{1} << 31))
      throw manifest_error(source, node, std::string("attribute '") + key + "' = '" + text + "' is not a count of 1 to 2^31");
    return v;
  };
  const std::size_t n = count("vertices"), f = count("faces");
  if (const std::string* texels = node.attribute("texels"); texels && *texels != "uv") throw manifest_error(source, node, "texels must be uv");
  const auto rows = [](std::size_t c) { return static_cast<std::uint32_t>((c + kMeshRowLength - 1) / kMeshRowLength); };
  auto vertices = [&](const char* key, std::uint32_t channels) {
    return read_array(reader, required_attribute(source, node, key), kMeshRowLength, rows(n), channels, source);
  };
  TriangleMesh mesh;
  const BigBuffer<float> p = vertices("positions", 3), nm = vertices("normals", 3), t = vertices("tangents", 3), uv = vertices("uvs", 2);
  mesh.positions.resize(n), mesh.normals.resize(n), mesh.tangents.resize(n), mesh.uvs.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    mesh.positions[v] = {p[3 * v], p[3 * v + 1], p[3 * v + 2]};
    mesh.normals[v] = {nm[3 * v], nm[3 * v + 1], nm[3 * v + 2]};
    mesh.tangents[v] = {t[3 * v], t[3 * v + 1], t[3 * v + 2]};
    mesh.uvs[v] = {uv[2 * v], uv[2 * v + 1]};
    if (!(mesh.uvs[v].minCoeff() >= 0 && mesh.uvs[v].maxCoeff() <= 1))
      throw InputError(source + ": mesh vertex " + std::to_string(v) + ": its UV lies outside the " + std::to_string(w) + " x " + std::to_string(h) + " texture");
  }
  const MapInfo& faces = reader.map(required_attribute(source, node, "indices"));
  if (faces.width != kMeshRowLength || faces.height != rows(f) || faces.channels != 3 || faces.dtype != Dtype::U32)
    throw InputError(source + ": map '" + faces.name + "' must be u32, 3 channels, " + std::to_string(kMeshRowLength) + " x " + std::to_string(rows(f)));
  const std::vector<std::uint8_t> bytes = reader.read_map(faces);
  mesh.faces.resize(f);
  for (std::size_t i = 0; i < f; ++i) std::memcpy(mesh.faces[i].data(), &bytes[12 * i], 12);
  validate_mesh(mesh, source + ": mesh");
  return mesh;
}

}  // namespace

std::string spax_version_string() { return "spax " SPAX_VERSION_STRING; }

void write_spax(const std::filesystem::path& path, const Material& material, const SpaxWriteOptions& options) {
  const auto* svbrdf = dynamic_cast<const SvbrdfWard*>(&material.primary());
  const auto* dichromatic = dynamic_cast<const DichromaticBlinnPhong*>(&material.primary());
  const auto* btf = dynamic_cast<const BtfDfmfRepresentation*>(&material.primary());
  if (!svbrdf && !dichromatic && !btf) throw InputError(path.string() + ": only SVBRDF (Lambert + Ward), dichromatic (Blinn-Phong) and BTF (DFMF) materials can be written");
  const Heightfield& hf = material.heightfield;
  const std::uint32_t w = static_cast<std::uint32_t>(hf.width()), h = static_cast<std::uint32_t>(hf.height());
  const std::size_t bands = material.primary().grid().count;
  const Dtype appearance = options.half ? Dtype::F16 : Dtype::F32;

  SpaxWriter writer(path, options.level);
  auto add_array = [&](const std::string& name, const float* data, std::uint32_t width, std::uint32_t height, std::uint32_t channels, Dtype dtype,
                       const std::string& meaning) {
    MapInfo m{name, meaning, dtype, width, height, channels, options.tile, {}};
    writer.add_map(m, [&](std::uint32_t tx, std::uint32_t ty) { return float_tile(data, width, channels, m, tx, ty); });
  };
  auto add_floats = [&](const std::string& name, const float* data, std::uint32_t channels, Dtype dtype, const std::string& meaning) {
    add_array(name, data, w, h, channels, dtype, meaning);
  };
  add_floats("height", hf.heights().data(), 1, Dtype::F32, "height above the reference plane, mm");
  if (!material.regions.empty()) {
    MapInfo m{"regions", "region index (see <regions>)", Dtype::U16, w, h, 1, options.tile, {}};
    writer.add_map(m, [&](std::uint32_t tx, std::uint32_t ty) {
      std::vector<std::uint8_t> out(m.tile_bytes(tx, ty));
      std::size_t k = 0;
      for (std::size_t y = 0; y < m.tile_height(ty); ++y)
        for (std::size_t x = 0; x < m.tile_width(tx); ++x) {
          const std::uint16_t r = material.regions[(ty * std::size_t(m.tile) + y) * w + tx * std::size_t(m.tile) + x];
          std::memcpy(&out[k], &r, 2), k += 2;
        }
      return out;
    });
  }
  if (svbrdf) {
    add_floats("kd", svbrdf->kd.data(), static_cast<std::uint32_t>(bands), appearance, "diffuse reflectance kd at the grid wavelengths");
    add_floats("ks", svbrdf->ks.data(), static_cast<std::uint32_t>(bands), appearance, "specular colour ks (a tint) at the grid wavelengths");
    std::vector<float> alpha(2 * std::size_t(w) * h);
    for (std::size_t t = 0; t < std::size_t(w) * h; ++t) alpha[2 * t] = svbrdf->alpha_x[t], alpha[2 * t + 1] = svbrdf->alpha_y[t];
    add_floats("alpha", alpha.data(), 2, appearance, "Ward roughness alpha_x, alpha_y");
    add_floats("phi", svbrdf->phi.data(), 1, appearance, "anisotropy rotation about the normal, rad");
    add_floats("f0", svbrdf->f0.data(), 1, appearance, "Schlick F0");
    add_floats("normal", svbrdf->normal.front().data(), 3, appearance, "shading normal x, y, z in the surface frame");
  } else if (btf) {
    const DfmfBtf& b = btf->btf();
    auto directions = [&](const std::string& name, const std::vector<BtfDirection>& d, const char* meaning) {
      add_array(name, &d.front().theta, static_cast<std::uint32_t>(d.size()), 1, 2, Dtype::F32, meaning);
    };
    directions("btf_views", b.views, "sampled view directions theta, phi (rad) in the surface frame");
    directions("btf_lights", b.lights, "sampled light directions theta, phi (rad) in the surface frame");
    const Eigen::MatrixXf basis = btf->spectral_basis();
    add_array("btf_basis", basis.data(), static_cast<std::uint32_t>(bands), static_cast<std::uint32_t>(b.channels.size()), 1, Dtype::F32,
              "one spectrum per channel at the grid wavelengths: a texel's spectrum is the channels' values times these");
    for (std::size_t c = 0; c < b.channels.size(); ++c) {
      using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
      const DfmfChannel& f = b.channels[c];
      const std::string id = std::to_string(c);
      const auto k = static_cast<std::uint32_t>(f.S.size());
      const RowMajor u = f.U, sxv = f.SxV;
      add_array("btf_s_" + id, f.S.data(), k, 1, 1, Dtype::F32, "DFMF singular values of channel " + id);
      add_array("btf_u_" + id, u.data(), k, static_cast<std::uint32_t>(u.rows()), 1, appearance, "DFMF U of channel " + id + ": row view * lights + light, one column per component");
      add_floats("btf_sxv_" + id, sxv.data(), k, appearance, "DFMF S x V of channel " + id + ": one value per component per texel");
    }
  } else {
    add_floats("kd", dichromatic->kd.data(), static_cast<std::uint32_t>(bands), appearance, "diffuse reflectance kd at the grid wavelengths");
    add_floats("ks", dichromatic->ks.data(), static_cast<std::uint32_t>(bands), appearance, "Blinn-Phong Ks at the grid wavelengths, sr^-1");
    add_floats("exponent", dichromatic->exponent.data(), 1, appearance, "Blinn-Phong exponent Ke");
    add_floats("normal", dichromatic->normal.front().data(), 3, appearance, "shading normal x, y, z in the surface frame");
  }
  for (const AuxiliaryMap& a : material.auxiliary) {
    if (a.values.size() != std::size_t(w) * h) throw std::invalid_argument("write_spax: auxiliary map '" + a.name + "' does not match the heightfield");
    add_floats(a.name, a.values.data(), 1, Dtype::F32, a.meaning);
  }

  // A whole object's mesh (format 1.1): vertex arrays and faces as maps of kMeshRowLength
  // columns, the last row padded with zeros, the counts in <mesh>.
  const TriangleMesh* mesh = material.mesh.get();
  if (mesh) {
    const std::size_t n = mesh->positions.size(), f = mesh->faces.size();
    if (mesh->normals.size() != n || mesh->tangents.size() != n || mesh->uvs.size() != n)
      throw std::invalid_argument("write_spax: an object's mesh needs a normal, a tangent and a UV per vertex");
    auto rows = [](std::size_t count) { return static_cast<std::uint32_t>((count + kMeshRowLength - 1) / kMeshRowLength); };
    auto vertex_map = [&](const std::string& name, const float* data, std::uint32_t channels, const std::string& meaning) {
      std::vector<float> padded(std::size_t(rows(n)) * kMeshRowLength * channels, 0.0f);
      std::copy(data, data + n * channels, padded.begin());
      add_array(name, padded.data(), kMeshRowLength, rows(n), channels, Dtype::F32, meaning);
    };
    vertex_map("mesh_positions", mesh->positions.front().data(), 3, "vertex positions x, y, z, mm");
    vertex_map("mesh_normals", mesh->normals.front().data(), 3, "vertex normals (unit)");
    vertex_map("mesh_tangents", mesh->tangents.front().data(), 3, "vertex tangents (unit, perpendicular to the normal): the anisotropy reference, phi = 0");
    vertex_map("mesh_uvs", mesh->uvs.front().data(), 2, "vertex UVs: texel (x, y) at (x / (width - 1), y / (height - 1))");
    MapInfo m{"mesh_faces", "triangle vertex indices, counter-clockwise seen from outside", Dtype::U32, kMeshRowLength, rows(f), 3, options.tile, {}};
    writer.add_map(m, [&](std::uint32_t tx, std::uint32_t ty) {
      std::vector<std::uint8_t> out(m.tile_bytes(tx, ty), 0);
      std::size_t k = 0;
      for (std::size_t y = 0; y < m.tile_height(ty); ++y)
        for (std::size_t x = 0; x < m.tile_width(tx); ++x, k += 12) {
          const std::size_t face = (ty * std::size_t(m.tile) + y) * kMeshRowLength + tx * std::size_t(m.tile) + x;
          if (face < f) std::memcpy(&out[k], mesh->faces[face].data(), 12);
        }
      return out;
    });
  }

  bool anisotropic = false;
  for (std::size_t t = 0; svbrdf && t < std::size_t(w) * h && !anisotropic; ++t) anisotropic = svbrdf->alpha_x[t] != svbrdf->alpha_y[t];
  const WavelengthGrid& g = material.primary().grid();
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<spax major=\"" + std::to_string(kSpaxMajor) + "\" minor=\"" +
                  std::to_string(kSpaxMinor) + "\">\n";
  x += "  <material name=\"" + xml_escape(material.name) + "\" width_mm=\"" + detail::shortest_number(hf.extent_x()) + "\" height_mm=\"" +
       detail::shortest_number(hf.extent_y()) + "\">\n";
  x += "    <units length=\"mm\" wavelength=\"nm\" reflectance=\"factor\" angle=\"rad\"/>\n";
  x += "    <grid start_nm=\"" + detail::shortest_number(g.start) + "\" step_nm=\"" + detail::shortest_number(g.step) + "\" count=\"" + std::to_string(g.count) + "\"/>\n";
  x += "    <heightfield map=\"height\" pitch_mm=\"" + detail::shortest_number(hf.pitch()) + "\"/>\n";
  if (mesh)
    x += "    <mesh vertices=\"" + std::to_string(mesh->positions.size()) + "\" faces=\"" + std::to_string(mesh->faces.size()) +
         "\" positions=\"mesh_positions\" normals=\"mesh_normals\" tangents=\"mesh_tangents\" uvs=\"mesh_uvs\" indices=\"mesh_faces\" texels=\"uv\"/>\n";
  if (svbrdf) {
    x += "    <representation type=\"svbrdf\">\n      <diffuse model=\"lambert\" color=\"kd\"/>\n";
    x += "      <specular model=\"ward\" variant=\"" + ward_variant_name(svbrdf->variant()) + "\" fresnel=\"" +
         (svbrdf->fresnel() ? "schlick" : "none") + "\" anisotropic=\"" + (anisotropic ? "yes" : "no") +
         "\" color=\"ks\" lobes=\"alpha\" rotation=\"phi\" f0=\"f0\" normal=\"normal\"/>\n    </representation>\n";
  } else if (btf) {
    const DfmfBtf& b = btf->btf();
    x += "    <representation type=\"btf-dfmf\" colour_model=\"" + std::to_string(b.colour_model) + "\" cosine=\"" + (b.cosine_in_data ? "yes" : "no") +
         "\" views=\"btf_views\" lights=\"btf_lights\" basis=\"btf_basis\" units=\"pi f (reflectance factor)\">\n";
    for (std::size_t c = 0; c < b.channels.size(); ++c) {
      const std::string id = std::to_string(c);
      x += "      <channel name=\"" + xml_escape(b.channel_names[c]) + "\" s=\"btf_s_" + id + "\" u=\"btf_u_" + id + "\" sxv=\"btf_sxv_" + id + "\"/>\n";
    }
    x += "    </representation>\n";
  } else {
    x += "    <representation type=\"dichromatic\">\n      <diffuse model=\"lambert\" color=\"kd\"/>\n";
    x += "      <specular model=\"blinn-phong\" color=\"ks\" exponent=\"exponent\" normal=\"normal\"/>\n    </representation>\n";
  }
  if (!material.regions.empty()) {
    x += "    <regions map=\"regions\">\n";
    for (std::size_t r = 0; r < material.region_names.size(); ++r)
      x += "      <region index=\"" + std::to_string(r) + "\" name=\"" + xml_escape(material.region_names[r]) + "\"/>\n";
    x += "    </regions>\n";
  }
  if (!material.auxiliary.empty()) {
    x += "    <auxiliary>\n";
    for (const AuxiliaryMap& a : material.auxiliary) x += "      <entry map=\"" + xml_escape(a.name) + "\"/>\n";
    x += "    </auxiliary>\n";
  }
  x += "    <colour space=\"spectral\" observer=\"1931\" note=\"linear reflectance factors on the grid\"/>\n";
  x += "    <provenance>\n      <entry key=\"software\" value=\"" + xml_escape(spax_version_string()) + "\"/>\n";
  for (const auto& [key, value] : material.metadata)
    if (key != "software") x += "      <entry key=\"" + xml_escape(key) + "\" value=\"" + xml_escape(value) + "\"/>\n";
  x += "    </provenance>\n";
  x += map_elements_xml(writer.maps(), "    ");
  x += "  </material>\n</spax>\n";
  writer.finish(x);
}

Material read_spax(const std::filesystem::path& path) {
  const std::string source = path.string();
  const SpaxReader reader(path);
  const XmlNode& material_node = *reader.manifest().child("material");
  auto fail = [&](const XmlNode& node, const std::string& problem) { return manifest_error(source, node, problem); };
  auto required = [&](const XmlNode& node, const char* key) -> const std::string& { return required_attribute(source, node, key); };
  auto real = [&](const XmlNode& node, const char* key) {
    const std::string& text = required(node, key);
    double v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
      throw fail(node, std::string("attribute '") + key + "' = '" + text + "' is not a finite number");
    return v;
  };
  auto child = [&](const XmlNode& node, const char* name) -> const XmlNode& {
    if (const XmlNode* c = node.child(name)) return *c;
    throw fail(node, std::string("missing <") + name + ">");
  };

  const XmlNode& grid_node = child(material_node, "grid");
  const double count = real(grid_node, "count");
  if (!(count >= 1 && count <= 4096 && count == std::floor(count))) throw fail(grid_node, "count must be 1..4096");
  const double start = real(grid_node, "start_nm"), step = real(grid_node, "step_nm");
  if (!(start > 0) || !(step > 0)) throw fail(grid_node, "start_nm and step_nm must be positive");
  const WavelengthGrid grid{start, step, static_cast<std::size_t>(count)};

  const XmlNode& hf_node = child(material_node, "heightfield");
  const double pitch = real(hf_node, "pitch_mm");
  if (!(pitch > 0)) throw fail(hf_node, "pitch_mm must be positive");
  const MapInfo& height = reader.map(required(hf_node, "map"));
  if (height.channels != 1 || height.dtype != Dtype::F32 || height.width < 2 || height.height < 2)
    throw InputError(source + ": the height map must be f32, one channel, at least 2 x 2");
  const std::uint32_t w = height.width, h = height.height;
  const BigBuffer<float> height_values = read_floats(reader, height);
  std::vector<float> heights(height_values.begin(), height_values.end());
  for (std::size_t i = 0; i < heights.size(); ++i)
    if (!std::isfinite(heights[i]))
      throw InputError(source + ": height map: texel (" + std::to_string(i % w) + ", " + std::to_string(i / w) + ") is not finite");

  const XmlNode& rep = child(material_node, "representation");
  const std::string& type = required(rep, "type");
  if (type != "svbrdf" && type != "dichromatic" && type != "btf-dfmf") throw fail(rep, "representation type '" + type + "' is not supported by this spax");
  auto load = [&](const std::string& name, std::uint32_t channels) { return read_array(reader, name, w, h, channels, source); };
  const std::size_t texels = std::size_t(w) * h;
  auto load_normals = [&](const std::string& name) {
    const BigBuffer<float> normal = load(name, 3);
    BigBuffer<Eigen::Vector3f> out(texels);
    for (std::size_t t = 0; t < texels; ++t) out[t] = Eigen::Vector3f(normal[3 * t], normal[3 * t + 1], normal[3 * t + 2]);
    return out;
  };
  std::shared_ptr<const Representation> representation;
  if (type == "btf-dfmf") {
    representation = read_btf_representation(reader, rep, grid, w, h, source);
  } else if (type == "dichromatic") {
    const XmlNode& diffuse = child(rep, "diffuse");
    const XmlNode& specular = child(rep, "specular");
    if (required(diffuse, "model") != "lambert") throw fail(diffuse, "diffuse model must be lambert");
    if (required(specular, "model") != "blinn-phong") throw fail(specular, "the dichromatic specular model must be blinn-phong");
    auto d = std::make_shared<DichromaticBlinnPhong>(w, h, grid);
    d->kd = load(required(diffuse, "color"), static_cast<std::uint32_t>(grid.count));
    d->ks = load(required(specular, "color"), static_cast<std::uint32_t>(grid.count));
    d->exponent = load(required(specular, "exponent"), 1);
    d->normal = load_normals(required(specular, "normal"));
    try {
      d->validate();
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
    representation = d;
  } else {
    const XmlNode& diffuse = child(rep, "diffuse");
    const XmlNode& specular = child(rep, "specular");
    if (required(diffuse, "model") != "lambert") throw fail(diffuse, "diffuse model must be lambert");
    if (required(specular, "model") != "ward") throw fail(specular, "specular model must be ward");
    WardVariant variant;
    try {
      variant = ward_variant_by_name(required(specular, "variant"));
    } catch (const InputError& e) {
      throw fail(specular, e.what());
    }
    const std::string& fresnel = required(specular, "fresnel");
    if (fresnel != "none" && fresnel != "schlick") throw fail(specular, "fresnel must be none or schlick");
    SvbrdfWard::Maps maps;
    maps.kd = load(required(diffuse, "color"), static_cast<std::uint32_t>(grid.count));
    maps.ks = load(required(specular, "color"), static_cast<std::uint32_t>(grid.count));
    const BigBuffer<float> alpha = load(required(specular, "lobes"), 2);
    maps.alpha_x.resize(texels), maps.alpha_y.resize(texels);
    for (std::size_t t = 0; t < texels; ++t) maps.alpha_x[t] = alpha[2 * t], maps.alpha_y[t] = alpha[2 * t + 1];
    maps.phi = load(required(specular, "rotation"), 1);
    maps.f0 = load(required(specular, "f0"), 1);
    maps.normal = load_normals(required(specular, "normal"));
    auto svbrdf = std::make_shared<SvbrdfWard>(w, h, grid, variant, fresnel == "schlick", std::move(maps));
    try {
      svbrdf->validate();
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.what());
    }
    representation = svbrdf;
  }

  Material m;
  m.name = required(material_node, "name");
  m.heightfield = Heightfield(w, h, pitch, std::move(heights));
  m.representations.push_back(representation);
  if (const XmlNode* regions = material_node.child("regions")) {
    const MapInfo& rm = reader.map(required(*regions, "map"));
    if (rm.width != w || rm.height != h || rm.channels != 1 || rm.dtype != Dtype::U16)
      throw InputError(source + ": the regions map must be u16, one channel, " + std::to_string(w) + "x" + std::to_string(h));
    for (const XmlNode* r : regions->children_named("region")) {
      const double index = real(*r, "index");
      if (index != static_cast<double>(m.region_names.size())) throw fail(*r, "region indices must run 0, 1, 2, ... in order");
      m.region_names.push_back(required(*r, "name"));
    }
    const std::vector<std::uint8_t> bytes = reader.read_map(rm);
    m.regions.resize(std::size_t(w) * h);
    for (std::size_t t = 0; t < m.regions.size(); ++t) {
      std::memcpy(&m.regions[t], &bytes[2 * t], 2);
      if (m.regions[t] >= m.region_names.size())
        throw InputError(source + ": regions map: texel (" + std::to_string(t % w) + ", " + std::to_string(t / w) + ") names region " +
                         std::to_string(m.regions[t]) + ", but only " + std::to_string(m.region_names.size()) + " are listed");
    }
  }
  if (const XmlNode* mesh = material_node.child("mesh")) m.mesh = std::make_shared<const TriangleMesh>(read_mesh(reader, *mesh, w, h, source));
  if (const XmlNode* auxiliary = material_node.child("auxiliary"))
    for (const XmlNode* e : auxiliary->children_named("entry")) {
      const MapInfo& info = reader.map(required(*e, "map"));
      const BigBuffer<float> values = load(info.name, 1);
      m.auxiliary.push_back({info.name, info.meaning, std::vector<float>(values.begin(), values.end())});
    }
  if (const XmlNode* provenance = material_node.child("provenance"))
    for (const XmlNode* e : provenance->children_named("entry"))
      if (required(*e, "key") != "software") m.metadata[required(*e, "key")] = required(*e, "value");
  return m;
}

}  // namespace spax
