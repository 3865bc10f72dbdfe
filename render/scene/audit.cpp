#include "render/scene/audit.hpp"

#include <algorithm>
#include <cmath>

#include "render/material/heightfield_surface.hpp"
#include "render/material/object_surface.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/delta_e.hpp"

namespace spax {

DeltaEStats delta_e_stats(std::vector<float> v) {
  DeltaEStats s;
  s.pixels = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (float x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  const std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.p95 = v[std::min(n - 1, static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n))) - 1)];
  s.max = v.back();
  return s;
}


std::vector<IlluminantAudit> audit_surface(const AppearanceSurface& surface, const std::vector<SampledSpectrum>& illuminants,
                                           const AuditOptions& options) {
  const std::vector<std::uint16_t>& regions = surface.regions();
  const std::vector<std::string>& region_names = surface.region_names();
  std::vector<IlluminantAudit> out;
  const double renders = 2.0 * static_cast<double>(illuminants.size());
  for (const SampledSpectrum& spd : illuminants) {
    Light light;
    light.direction = spherical_direction(options.light_theta, options.light_phi);
    light.spd = spd;
    RenderOptions spectral_options;
    spectral_options.rgb_space = options.rgb_space;
    spectral_options.rgb_method = options.rgb_method;
    spectral_options.filter = options.filter;
    spectral_options.samples_per_pixel = options.samples_per_pixel;
    const double done = 2.0 * static_cast<double>(out.size());
    if (options.progress) spectral_options.progress = [&](double f) { options.progress((done + f) / renders); };
    RenderOptions rgb_options = spectral_options;
    rgb_options.mode = RenderMode::Rgb;
    if (options.progress) rgb_options.progress = [&](double f) { options.progress((done + 1 + f) / renders); };

    IlluminantAudit a;
    a.name = spd.name;
    a.spd = spd;
    a.spectral = render(surface, options.camera, {light}, spectral_options);
    a.rgb = render(surface, options.camera, {light}, rgb_options);
    const std::size_t pixels = a.spectral.xyz.size();
    a.delta_e.assign(pixels, 0.f);
    a.valid.assign(pixels, false);
    std::vector<std::vector<float>> per_region(region_names.size());
    std::vector<float> all;
    const Eigen::Vector3d white = a.spectral.white;  // the same reference white for both renders
    for (std::size_t p = 0; p < pixels; ++p) {
      const int t = a.spectral.texel[p];
      if (t < 0 || a.spectral.coverage[p] < 1) continue;  // the background blended in
      const std::size_t region = regions.empty() ? 0 : regions[static_cast<std::size_t>(t)];
      if (region_names.size() > region && region_names[region] == "none") continue;
      if (a.spectral.mixed[p]) continue;  // the filter mixes two regions' spectra: neither's
      const Eigen::Vector3d lab_s = xyz_to_lab(a.spectral.xyz[p].cast<double>(), white);
      const Eigen::Vector3d lab_r = xyz_to_lab(a.rgb.xyz[p].cast<double>(), white);
      const float de = static_cast<float>(delta_e_2000(lab_s, lab_r));
      a.delta_e[p] = de;
      a.valid[p] = true;
      all.push_back(de);
      if (region < per_region.size()) per_region[region].push_back(de);
    }
    a.stats = delta_e_stats(all);
    for (std::size_t r = 0; r < per_region.size(); ++r)
      if (region_names[r] != "none") a.regions.push_back({region_names[r], delta_e_stats(per_region[r])});
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<IlluminantAudit> audit_material(const Material& material, const std::vector<SampledSpectrum>& illuminants, const AuditOptions& options) {
  return audit_surface(HeightfieldSurface(material), illuminants, options);
}

std::vector<IlluminantAudit> audit_object(const Object& object, const std::vector<SampledSpectrum>& illuminants, const AuditOptions& options) {
  return audit_surface(ObjectSurface(object), illuminants, options);
}

}  // namespace spax
