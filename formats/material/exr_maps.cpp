#include "formats/material/exr_maps.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "formats/base/atomic_file.hpp"
#include "formats/material/spax_material.hpp"
#include "formats/material/spectral_exr.hpp"
#include "formats/base/text_lines.hpp"
#include "formats/base/xml_tree.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/reflectance_rgb.hpp"

namespace spax {
namespace {

SpectralImage spectral_map(const SvbrdfWard& s, const BigBuffer<float>& values) {
  SpectralImage image{s.width(), s.height(), {}, std::vector<float>(values.begin(), values.end()), {}, false};
  for (std::size_t k = 0; k < s.grid().count; ++k) image.wavelengths.push_back(s.grid()[k]);
  // Previews: linear sRGB of the reflectance under D65, the perfect white at (1, 1, 1).
  const ReflectanceToRgb to_rgb = ReflectanceToRgb::make(
      RgbSpace::by_name("srgb"), TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), s.grid()));
  const std::size_t bands = s.grid().count;
  image.preview_rgb.resize(s.width() * s.height() * 3);
  std::vector<double> r(bands);
  for (std::size_t t = 0; t < s.width() * s.height(); ++t) {
    for (std::size_t k = 0; k < bands; ++k) r[k] = values[t * bands + k];
    const Eigen::Vector3d rgb = to_rgb.rgb(r);
    for (int c = 0; c < 3; ++c) image.preview_rgb[3 * t + c] = static_cast<float>(rgb[c]);
  }
  return image;
}

}  // namespace

void export_exr_maps(const std::filesystem::path& dir, const Material& material, bool half, ExrCompression compression) {
  const auto* s = dynamic_cast<const SvbrdfWard*>(&material.primary());
  if (!s) throw InputError(dir.string() + ": only SVBRDF materials can be exported as EXR maps so far");
  // Built beside the target and renamed at the end: a failure leaves no half-written folder.
  AtomicFolder folder(dir);
  const std::filesystem::path& work = folder.path();
  {
    const std::size_t w = s->width(), h = s->height(), n = w * h;
    write_spectral_exr(work / "kd.exr", spectral_map(*s, s->kd), half, compression);
    write_spectral_exr(work / "ks.exr", spectral_map(*s, s->ks), half, compression);
    ChannelImage alpha{w, h, {"alpha_x", "alpha_y"}, std::vector<float>(2 * n)};
    for (std::size_t t = 0; t < n; ++t) alpha.values[2 * t] = s->alpha_x[t], alpha.values[2 * t + 1] = s->alpha_y[t];
    write_channel_exr(work / "alpha.exr", alpha, half, compression);
    write_channel_exr(work / "phi.exr", {w, h, {"phi"}, {s->phi.begin(), s->phi.end()}}, half, compression);
    write_channel_exr(work / "f0.exr", {w, h, {"f0"}, {s->f0.begin(), s->f0.end()}}, half, compression);
    ChannelImage normal{w, h, {"X", "Y", "Z"}, std::vector<float>(3 * n)};
    for (std::size_t t = 0; t < n; ++t)
      for (int c = 0; c < 3; ++c) normal.values[3 * t + c] = s->normal[t][c];
    write_channel_exr(work / "normal.exr", normal, half, compression);
    write_channel_exr(work / "height.exr", {w, h, {"Z"}, material.heightfield.heights()}, false, compression);  // mm, always f32
    if (!material.regions.empty()) {
      ChannelImage regions{w, h, {"region"}, std::vector<float>(n)};
      for (std::size_t t = 0; t < n; ++t) regions.values[t] = material.regions[t];  // exact in f32 below 2^24
      write_channel_exr(work / "regions.exr", regions, false, compression);
    }
    if (!material.auxiliary.empty()) {  // a fit's residual, iterations, flags and clusters: one channel each
      ChannelImage aux{w, h, {}, std::vector<float>(n * material.auxiliary.size())};
      for (std::size_t a = 0; a < material.auxiliary.size(); ++a) {
        const AuxiliaryMap& map = material.auxiliary[a];
        if (map.values.size() != n) throw std::invalid_argument("export_exr_maps: auxiliary map '" + map.name + "' has the wrong size");
        aux.channels.push_back(map.name);
        for (std::size_t t = 0; t < n; ++t) aux.values[t * material.auxiliary.size() + a] = map.values[t];
      }
      write_channel_exr(work / "auxiliary.exr", aux, false, compression);
    }
    std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<spax-exr-maps version=\"1\">\n";
    x += "  <material name=\"" + xml_escape(material.name) + "\" pitch_mm=\"" + detail::shortest_number(material.heightfield.pitch()) + "\" width=\"" +
         std::to_string(w) + "\" height=\"" + std::to_string(h) + "\"/>\n";
    x += "  <svbrdf variant=\"" + ward_variant_name(s->variant()) + "\" fresnel=\"" + (s->fresnel() ? "schlick" : "none") + "\"/>\n";
    x += "  <map file=\"kd.exr\" meaning=\"diffuse reflectance kd, spectral (T.*nm) with sRGB/D65 preview\"/>\n";
    x += "  <map file=\"ks.exr\" meaning=\"specular colour ks, spectral (T.*nm) with sRGB/D65 preview\"/>\n";
    x += "  <map file=\"alpha.exr\" meaning=\"Ward alpha_x, alpha_y\"/>\n  <map file=\"phi.exr\" meaning=\"anisotropy rotation, rad\"/>\n";
    x += "  <map file=\"f0.exr\" meaning=\"Schlick F0\"/>\n  <map file=\"normal.exr\" meaning=\"shading normal X, Y, Z in the surface frame\"/>\n";
    x += "  <map file=\"height.exr\" meaning=\"height Z in mm above the reference plane\"/>\n";
    if (!material.regions.empty()) {
      x += "  <map file=\"regions.exr\" meaning=\"region index\"/>\n";
      for (std::size_t r = 0; r < material.region_names.size(); ++r)
        x += "  <region index=\"" + std::to_string(r) + "\" name=\"" + xml_escape(material.region_names[r]) + "\"/>\n";
    }
    for (const AuxiliaryMap& map : material.auxiliary)
      x += "  <auxiliary file=\"auxiliary.exr\" channel=\"" + xml_escape(map.name) + "\" meaning=\"" + xml_escape(map.meaning) + "\"/>\n";
    for (const auto& [k, v] : material.metadata) x += "  <provenance key=\"" + xml_escape(k) + "\" value=\"" + xml_escape(v) + "\"/>\n";
    x += "</spax-exr-maps>\n";
    write_file_atomically(work / "material.xml", x);
  }
  folder.commit();
}

Material import_exr_maps(const std::filesystem::path& dir) {
  const std::filesystem::path xml_path = dir / "material.xml";
  const XmlNode root = parse_xml(detail::read_text_file(xml_path, 16 << 20), xml_path.string());
  auto fail = [&](const std::string& problem) { return InputError(xml_path.string() + ": " + problem); };
  const XmlNode* mat = root.child("material");
  const XmlNode* brdf = root.child("svbrdf");
  if (root.name != "spax-exr-maps" || !mat || !brdf) throw fail("not a spax EXR-map description (<spax-exr-maps> with <material> and <svbrdf>)");
  auto attr = [&](const XmlNode* n, const char* key) {
    const std::string* v = n->attribute(key);
    if (!v) throw fail("line " + std::to_string(n->line) + ": missing attribute '" + key + "'");
    return *v;
  };
  double pitch = 0;
  if (!detail::parse_finite(attr(mat, "pitch_mm"), pitch) || !(pitch > 0)) throw fail("pitch_mm must be a positive number");
  const std::string fresnel = attr(brdf, "fresnel");
  if (fresnel != "none" && fresnel != "schlick") throw fail("fresnel must be none or schlick");

  const SpectralImage kd = read_spectral_exr(dir / "kd.exr"), ks = read_spectral_exr(dir / "ks.exr");
  const std::size_t w = kd.width, h = kd.height, n = w * h;
  if (w < 2 || h < 2) throw InputError((dir / "kd.exr").string() + ": needs at least 2 x 2 texels");
  if (ks.width != w || ks.height != h || ks.wavelengths != kd.wavelengths)
    throw InputError((dir / "ks.exr").string() + ": its size or wavelengths differ from kd.exr");
  const std::vector<double>& wl = kd.wavelengths;
  const double step = wl.size() > 1 ? wl[1] - wl[0] : 1.0;
  for (std::size_t k = 1; k < wl.size(); ++k)
    if (std::abs(wl[k] - wl[0] - step * static_cast<double>(k)) > 1e-6)
      throw InputError((dir / "kd.exr").string() + ": wavelengths are not evenly spaced; resample them onto a grid first");
  auto channels = [&](const char* file, const std::vector<std::string>& names) {
    const ChannelImage image = read_channel_exr(dir / file, names);
    if (image.width != w || image.height != h) throw InputError((dir / file).string() + ": size differs from kd.exr");
    return image.values;
  };
  WardVariant variant;
  try {
    variant = ward_variant_by_name(attr(brdf, "variant"));
  } catch (const InputError& e) {
    throw fail(e.what());
  }
  auto s = std::make_shared<SvbrdfWard>(w, h, WavelengthGrid{wl[0], step, wl.size()}, variant, fresnel == "schlick");
  s->kd.assign(kd.values.begin(), kd.values.end());
  s->ks.assign(ks.values.begin(), ks.values.end());
  const std::vector<float> alpha = channels("alpha.exr", {"alpha_x", "alpha_y"});
  for (std::size_t t = 0; t < n; ++t) s->alpha_x[t] = alpha[2 * t], s->alpha_y[t] = alpha[2 * t + 1];
  const std::vector<float> phi = channels("phi.exr", {"phi"}), f0 = channels("f0.exr", {"f0"});
  s->phi.assign(phi.begin(), phi.end());
  s->f0.assign(f0.begin(), f0.end());
  const std::vector<float> normal = channels("normal.exr", {"X", "Y", "Z"});
  for (std::size_t t = 0; t < n; ++t) s->normal[t] = Eigen::Vector3f(normal[3 * t], normal[3 * t + 1], normal[3 * t + 2]);
  try {
    s->validate();
  } catch (const InputError& e) {
    throw InputError(dir.string() + ": " + e.what());
  }
  std::vector<float> heights = channels("height.exr", {"Z"});
  for (float z : heights)
    if (!std::isfinite(z)) throw InputError((dir / "height.exr").string() + ": heights must be finite");

  Material m;
  m.name = attr(mat, "name");
  m.heightfield = Heightfield(w, h, pitch, std::move(heights));
  m.representations.push_back(s);
  for (const XmlNode* r : root.children_named("region")) m.region_names.push_back(attr(r, "name"));
  if (!m.region_names.empty()) {
    const std::vector<float> regions = channels("regions.exr", {"region"});
    for (float r : regions) {
      if (!(r >= 0 && r < static_cast<float>(m.region_names.size())) || r != std::floor(r))
        throw InputError((dir / "regions.exr").string() + ": region index " + format_number(r) + " is not one of the listed regions");
      m.regions.push_back(static_cast<std::uint16_t>(r));
    }
  }
  std::vector<std::string> aux_names;
  for (const XmlNode* a : root.children_named("auxiliary")) aux_names.push_back(attr(a, "channel"));
  if (!aux_names.empty()) {
    const std::vector<float> aux = channels("auxiliary.exr", aux_names);
    for (const XmlNode* a : root.children_named("auxiliary")) {
      AuxiliaryMap map{attr(a, "channel"), attr(a, "meaning"), std::vector<float>(n)};
      const std::size_t c = m.auxiliary.size();
      for (std::size_t t = 0; t < n; ++t) map.values[t] = aux[t * aux_names.size() + c];
      m.auxiliary.push_back(std::move(map));
    }
  }
  for (const XmlNode* p : root.children_named("provenance")) m.metadata[attr(p, "key")] = attr(p, "value");
  return m;
}

}  // namespace spax
