#include "formats/export/export_maps.hpp"

#include <algorithm>
#include <cmath>

#include "formats/base/atomic_file.hpp"
#include "formats/geometry/grid_mesh.hpp"
#include "formats/material/spectral_exr.hpp"
#include "render/brdf/ward_ggx_fit.hpp"
#include "spax/version.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"
#include "spectral/parallel.hpp"
#include "spectral/reflectance_rgb.hpp"

namespace spax {

void check_export_grid(const Material& material, const Representation& maps, const std::filesystem::path& out) {
  if (material.heightfield.width() != maps.width() || material.heightfield.height() != maps.height())
    throw InputError(out.string() + ": the material's maps and heightfield differ in size");
  if (maps.width() < 2 || maps.height() < 2) throw InputError(out.string() + ": an exported grid mesh needs at least 2 × 2 texels");
}

const SvbrdfWard& exportable_svbrdf(const Material& material, const std::filesystem::path& out, const std::string& target) {
  const auto* s = dynamic_cast<const SvbrdfWard*>(&material.primary());
  if (!s)
    throw InputError(out.string() + ": " + target + " takes Lambert + Ward SVBRDFs only; this material's '" + material.primary().type() +
                     "' representation would be lost");
  check_export_grid(material, *s, out);
  return *s;
}

ExportMaps export_maps(const SvbrdfWard& s, const std::string& illuminant, double specular_limit, LobeFit fit) {
  const std::size_t n = s.width() * s.height();
  const ReflectanceToRgb to_rgb =
      ReflectanceToRgb::make(RgbSpace::by_name("srgb"), TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name(illuminant), s.grid()));
  ExportMaps m;
  m.width = s.width(), m.height = s.height();
  m.normal.resize(n), m.tangent.resize(n);
  m.kd.resize(n), m.ks.resize(n), m.ggx_x.resize(n), m.ggx_y.resize(n), m.scale.resize(n), m.f0.resize(n), m.phi.resize(n), m.lobe_error.resize(n);
  std::vector<float> identity(n);
  std::vector<std::uint8_t> over(n, 0);
  WardGgxTable table(s.variant());
  parallel_for(n, [&](std::size_t begin, std::size_t end) {
    std::vector<double> spectrum(s.grid().count);
    auto rgb_of = [&](std::span<const float> values) {
      std::copy(values.begin(), values.end(), spectrum.begin());
      return Eigen::Vector3f(to_rgb.rgb(spectrum).cwiseMax(0.0).cast<float>());
    };
    for (std::size_t t = begin; t < end; ++t) {
      const std::size_t x = t % s.width(), y = t / s.width();
      m.kd[t] = rgb_of(s.basis(x, y, 0)), m.ks[t] = rgb_of(s.basis(x, y, 1));
      if (fit == LobeFit::Ggx) {
        GgxFit g = table(s.alpha_x[t], s.alpha_y[t]);
        if (specular_limit > 0 && g.scale * m.ks[t].maxCoeff() > specular_limit) {
          g = table(s.alpha_x[t], s.alpha_y[t], true);
          over[t] = m.ks[t].maxCoeff() > specular_limit * (1 + 1e-3);
        }
        m.ggx_x[t] = static_cast<float>(g.alpha_x), m.ggx_y[t] = static_cast<float>(g.alpha_y), m.scale[t] = static_cast<float>(g.scale);
        m.lobe_error[t] = static_cast<float>(g.rel_rmse), identity[t] = static_cast<float>(g.identity_rel_rmse);
      } else {
        m.ggx_x[t] = m.ggx_y[t] = 0, m.scale[t] = 1;
      }
      m.f0[t] = s.fresnel() ? s.f0[t] : 1.0f, m.phi[t] = s.phi[t];
      const LocalFrame frame = LocalFrame::from_normal(s.normal[t].cast<double>()).rotated(s.phi[t]);
      m.normal[t] = frame.normal.cast<float>(), m.tangent[t] = frame.tangent.cast<float>();
    }
  });
  for (std::size_t t = 0; t < n; ++t) {
    m.lobe_error_mean += m.lobe_error[t] / static_cast<double>(n), m.identity_error_mean += identity[t] / static_cast<double>(n);
    m.lobe_error_max = std::max<double>(m.lobe_error_max, m.lobe_error[t]);
    m.over_limit += over[t];
  }
  m.fits = table.fits();
  return m;
}

ExportReport lobe_report(const ExportMaps& m) {
  ExportReport r;
  r.texels = m.width * m.height, r.lobe_fits = m.fits, r.over_limit = m.over_limit;
  r.lobe_rel_rmse_mean = m.lobe_error_mean, r.lobe_rel_rmse_max = m.lobe_error_max, r.identity_rel_rmse_mean = m.identity_error_mean;
  return r;
}

void write_texture_exr(const std::filesystem::path& path, const ExportMaps& maps, const std::vector<std::string>& channels,
                       const std::function<void(std::size_t texel, float* out)>& value) {
  const std::size_t n = maps.width * maps.height, c = channels.size();
  ChannelImage image{maps.width, maps.height, channels, std::vector<float>(n * c)};
  for (std::size_t t = 0; t < n; ++t) value(t, &image.values[maps.pixel(t % maps.width, t / maps.width) * c]);
  write_channel_exr(path, image);
}

void write_colour_exr(const std::filesystem::path& path, const ExportMaps& maps, const std::function<Eigen::Vector3f(std::size_t)>& colour) {
  write_texture_exr(path, maps, {"R", "G", "B"}, [&](std::size_t t, float* o) {
    const Eigen::Vector3f c = colour(t);
    o[0] = c[0], o[1] = c[1], o[2] = c[2];
  });
}

void write_scalar_exr(const std::filesystem::path& path, const ExportMaps& maps, const std::function<float(std::size_t)>& value) {
  write_texture_exr(path, maps, {"Y"}, [&](std::size_t t, float* o) { o[0] = value(t); });
}

void write_normal_map_exr(const std::filesystem::path& path, const ExportMaps& maps) {
  write_colour_exr(path, maps, [&](std::size_t t) { return Eigen::Vector3f(0.5f * maps.normal[t].array() + 0.5f); });
}

GridMesh export_mesh(const Material& material, bool v_down) {
  if (material.mesh) return object_grid_mesh(*material.mesh, material.heightfield.width(), material.heightfield.height(), v_down);
  return grid_mesh(material.heightfield, v_down);
}

void write_mesh_ply(const std::filesystem::path& folder, const Material& material) {
  write_file_atomically(folder / "mesh.ply", grid_mesh_ply(grid_mesh(material.heightfield, false), "spax " SPAX_VERSION_STRING " heightfield of " + material.name + ", metres, z up"));
}

std::pair<double, double> axis_aligned_alpha(double ax, double ay, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  return {std::sqrt(ax * ax * c * c + ay * ay * s * s), std::sqrt(ax * ax * s * s + ay * ay * c * c)};
}

std::string approximation_note(const Material& material) {
  const auto it = material.metadata.find("approximated_from");
  return it == material.metadata.end() ? "" : " The material itself is approximated from " + it->second + ".";
}

}  // namespace spax
