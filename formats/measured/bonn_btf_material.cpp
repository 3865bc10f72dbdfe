#include "formats/measured/bonn_btf_material.hpp"

#include <charconv>
#include <cmath>
#include <memory>

#include "formats/base/text_lines.hpp"
#include "formats/base/xml_tree.hpp"
#include "render/material/btf_representation.hpp"
#include "spectral/error.hpp"
#include "spectral/linear_basis.hpp"

namespace spax {
namespace {

std::string float_list(const float* v, std::size_t n) {
  std::string out;
  char buffer[32];
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v[i]);  // shortest text that reads back to the same float
    if (i) out += ' ';
    out.append(buffer, r.ptr);
  }
  return out;
}

std::vector<float> parse_floats(const std::string& text, std::size_t expected, const std::string& what) {
  std::vector<float> out;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end) {
    while (p < end && *p == ' ') ++p;
    if (p == end) break;
    float v;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() || !std::isfinite(v)) throw InputError(what + ": value " + std::to_string(out.size()) + " is not a finite number");
    out.push_back(v), p = r.ptr;
  }
  if (out.size() != expected) throw InputError(what + ": " + std::to_string(out.size()) + " values, expected " + std::to_string(expected));
  return out;
}

double number(const XmlNode& n, const char* key, const std::string& where) {
  const std::string* v = n.attribute(key);
  double d = 0;
  if (!v || std::from_chars(v->data(), v->data() + v->size(), d).ec != std::errc() || !std::isfinite(d))
    throw InputError(where + ": <spax_btf> needs a number '" + key + "'");
  return d;
}

}  // namespace

Material material_from_bonn(DfmfBtf btf, const std::string& source) {
  btf.validate(source);
  const std::size_t w = btf.width, h = btf.height, n = btf.channels.size();
  Material m;
  m.name = source;
  m.metadata["source"] = source;
  WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);
  Eigen::MatrixXf basis;
  double pitch = btf.ppmm > 0 ? 1.0 / btf.ppmm : 1.0;
  std::vector<float> heights(w * h, 0.0f);
  if (btf.xml.find("<spax_btf") != std::string::npos) {
    const XmlNode root = parse_xml(btf.xml, source + " (header XML)");
    const std::string where = source + ": header XML";
    if (root.name != "spax_btf") throw InputError(where + ": the root is <" + root.name + ">, not <spax_btf>");
    const double count = number(root, "grid_count", where), start = number(root, "grid_start_nm", where), step = number(root, "grid_step_nm", where);
    if (!(count >= 1 && count <= 4096 && count == std::floor(count) && start > 0 && step > 0)) throw InputError(where + ": the grid is not 1..4096 positive wavelengths");
    grid = WavelengthGrid{start, step, static_cast<std::size_t>(count)};
    pitch = number(root, "pitch_mm", where);
    if (!(pitch > 0)) throw InputError(where + ": pitch_mm must be positive");
    const XmlNode* b = root.child("basis");
    const XmlNode* hf = root.child("heights");
    if (!b || !b->attribute("values") || !hf || !hf->attribute("values")) throw InputError(where + ": <spax_btf> needs <basis values> and <heights values>");
    const std::vector<float> values = parse_floats(*b->attribute("values"), grid.count * n, where + ": <basis>");
    basis = Eigen::Map<const Eigen::MatrixXf>(values.data(), static_cast<Eigen::Index>(grid.count), static_cast<Eigen::Index>(n));
    heights = parse_floats(*hf->attribute("values"), w * h, where + ": <heights>");
    if (const std::string* name = root.attribute("name")) m.name = *name;
  } else {
    std::vector<double> wavelengths;
    for (const std::string& c : btf.channel_names) {
      double nm = 0;
      const auto r = std::from_chars(c.data(), c.data() + c.size(), nm);
      if (r.ec == std::errc() && r.ptr == c.data() + c.size() && nm > 0) wavelengths.push_back(nm);
    }
    if (wavelengths.size() == n && n > 0) {
      for (std::size_t i = 1; i < n; ++i)
        if (!(wavelengths[i] > wavelengths[i - 1])) throw InputError(source + ": the channels' wavelengths do not ascend");
      basis = hat_basis(wavelengths, grid).cast<float>();
      m.metadata["spectra"] = "hat functions at the channels' wavelengths";
    } else if (n == 3) {
      basis = srgb_channel_basis(grid).cast<float>();
      m.metadata["spectra"] = "RGB channels as the smoothest spectra with those sRGB (D65) primaries";
    } else {
      throw InputError(source + ": " + std::to_string(n) + " channels that are neither R, G, B nor wavelengths: spax cannot tell their spectra");
    }
  }
  m.heightfield = Heightfield(w, h, pitch, std::move(heights));
  m.representations.push_back(std::make_shared<BtfDfmfRepresentation>(std::move(btf), grid, std::move(basis)));
  return m;
}

DfmfBtf bonn_from_material(const Material& material, const std::string& target) {
  const auto* rep = dynamic_cast<const BtfDfmfRepresentation*>(&material.primary());
  if (!rep) throw InputError(target + ": a Bonn BTF file holds BTFs; this material's representation is '" + material.primary().type() + "'");
  DfmfBtf b = rep->btf();
  const Heightfield& hf = material.heightfield;
  const WavelengthGrid& g = rep->grid();
  const Eigen::MatrixXf& basis = rep->spectral_basis();
  b.ppmm = static_cast<float>(1 / hf.pitch());
  b.xml = "<spax_btf version=\"1\" name=\"" + xml_escape(material.name) + "\" grid_start_nm=\"" + detail::shortest_number(g.start) + "\" grid_step_nm=\"" +
          detail::shortest_number(g.step) + "\" grid_count=\"" + std::to_string(g.count) + "\" pitch_mm=\"" + detail::shortest_number(hf.pitch()) + "\">" +
          "<basis values=\"" + float_list(basis.data(), static_cast<std::size_t>(basis.size())) + "\"/>" + "<heights values=\"" +
          float_list(hf.heights().data(), hf.heights().size()) + "\"/></spax_btf>";
  return b;
}

}  // namespace spax
