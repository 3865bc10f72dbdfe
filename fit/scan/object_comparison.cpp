#include "fit/scan/object_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "fit/samples/object_sample_store.hpp"
#include "fit/svbrdf/svbrdf_fit.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "render/surface/mesh_ray_caster.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/median.hpp"
#include "spectral/observer.hpp"

namespace spax {
namespace {

double degrees(double cosine) { return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI; }

// Barycentric weights (of the second and third corner) of p in face f.
std::pair<double, double> barycentric(const TriangleMesh& m, std::uint32_t f, const Vec3& p) {
  const Vec3 a = m.positions[m.faces[f][0]].cast<double>(), b = m.positions[m.faces[f][1]].cast<double>(), c = m.positions[m.faces[f][2]].cast<double>();
  const Vec3 e1 = b - a, e2 = c - a, d = p - a;
  const double d11 = e1.dot(e1), d12 = e1.dot(e2), d22 = e2.dot(e2), dp1 = d.dot(e1), dp2 = d.dot(e2), det = d11 * d22 - d12 * d12;
  if (!(std::abs(det) > 0)) return {0, 0};
  return {(d22 * dp1 - d12 * dp2) / det, (d11 * dp2 - d12 * dp1) / det};
}

// The lobe's axis of least roughness in world directions, with (αx ≤ αy) sorted so: a frame
// turned by φ, its tangent the αx axis.
struct Lobe {
  double ax, ay;
  Vec3 axis;  // direction of αx
};
Lobe sorted_lobe(const LocalFrame& frame, double ax, double ay, double phi) {
  const LocalFrame turned = frame.rotated(phi);
  return ax <= ay ? Lobe{ax, ay, turned.tangent} : Lobe{ay, ax, turned.bitangent};
}

}  // namespace

ObjectRecovery compare_object(const Material& scan, const Object& truth, double reach_mm) {
  const auto* fit = dynamic_cast<const SvbrdfWard*>(&scan.primary());
  const auto* true_rep = dynamic_cast<const SvbrdfWard*>(truth.appearance.get());
  if (!scan.mesh || !fit) throw InputError("object comparison: the scan must be an object with a Lambert + Ward representation");
  if (!true_rep || truth.texels != Object::Texels::PerRegion) throw InputError("object comparison: the truth must be a per-region Lambert + Ward object");
  const AuxiliaryMap* flags = nullptr;
  for (const AuxiliaryMap& a : scan.auxiliary)
    if (a.name == "fit_flag") flags = &a;
  if (!flags) throw InputError("object comparison: the scan has no fit_flag map");
  const AuxiliaryMap* lobes = nullptr;  // fit_lobe: 0 none, 1 neutral, 2 coloured (absent: every texel has one)
  for (const AuxiliaryMap& a : scan.auxiliary)
    if (a.name == "fit_lobe") lobes = &a;
  const std::size_t w = scan.heightfield.width(), h = scan.heightfield.height();
  const AtlasSurface surface = atlas_surface(*scan.mesh, w, h, scan.heightfield.pitch());
  const TriangleMesh& true_mesh = *truth.mesh;
  const MeshRayCaster caster(true_mesh);
  ObjectRecovery out;
  out.reach_mm = reach_mm > 0 ? reach_mm : 2 * scan.heightfield.pitch();
  const auto d65 = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), true_rep->grid());
  const auto d65_fit = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), fit->grid());
  struct Errors {
    std::vector<double> normal, alpha, phi, kd;
    std::size_t specular = 0, anisotropic = 0, missing = 0;
  };
  std::map<std::size_t, Errors> by_region;
  Errors all;
  for (std::size_t t = 0; t < w * h; ++t) {
    if (!surface.on_surface[t] || flags->values[t] != static_cast<float>(kTexelFitted)) continue;
    const auto closest = caster.closest_point(surface.point[t], out.reach_mm);
    if (!closest) {
      ++out.far_texels;
      continue;
    }
    const auto& face = true_mesh.faces[closest->face];
    const auto [b1, b2] = barycentric(true_mesh, closest->face, closest->point);
    const Vec3 true_normal = interpolate(true_mesh.normals, face, b1, b2).cast<double>().normalized();
    const Vec3 true_tangent = true_mesh.tangents.empty() ? Vec3(Vec3::UnitX()) : Vec3(interpolate(true_mesh.tangents, face, b1, b2).cast<double>());
    const std::size_t region = true_mesh.face_region.empty() ? 0 : true_mesh.face_region[closest->face];
    const LocalFrame true_frame = LocalFrame::from_normal(true_normal, true_tangent);
    // The truth's shading frame: its normal map turns its surface frame (as ObjectSurface does).
    const Vec3 true_shading = true_frame.to_world(true_rep->shading_normal(region, 0));
    const LocalFrame& frame = surface.frame[t];
    const std::size_t x = t % w, y = t / w;
    const Vec3 fit_normal = frame.to_world(fit->shading_normal(x, y));
    Errors* sets[2] = {&all, &by_region[region]};
    const double normal_deg = degrees(fit_normal.dot(true_shading));
    const Lobe true_lobe = sorted_lobe(LocalFrame::from_normal(true_shading, true_tangent), true_rep->alpha_x[region], true_rep->alpha_y[region], true_rep->phi[region]);
    const Lobe fit_lobe = sorted_lobe(LocalFrame::from_normal(fit_normal, frame.tangent), fit->alpha_x[t], fit->alpha_y[t], fit->phi[t]);
    double ks_mean = 0;
    for (float k : true_rep->basis(region, 0, 1)) ks_mean += k;
    ks_mean /= static_cast<double>(true_rep->grid().count);
    const auto true_kd = true_rep->basis(region, 0, 0), fit_kd = fit->basis(x, y, 0);
    const double kd_de = delta_e_2000(xyz_to_lab(d65.xyz(std::vector<double>(true_kd.begin(), true_kd.end())), d65.white),
                                      xyz_to_lab(d65_fit.xyz(std::vector<double>(fit_kd.begin(), fit_kd.end())), d65_fit.white));
    for (Errors* e : sets) {
      e->normal.push_back(normal_deg), e->kd.push_back(kd_de);
      if (ks_mean > 0.05) {
        ++e->specular;
        if (lobes && lobes->values[t] == 0) {
          ++e->missing;
          continue;
        }
        e->alpha.push_back(std::abs(fit_lobe.ax / true_lobe.ax - 1)), e->alpha.push_back(std::abs(fit_lobe.ay / true_lobe.ay - 1));
        if (true_lobe.ay > 1.5 * true_lobe.ax) {
          // Axes compared in the truth's tangent plane, modulo π.
          auto in_plane = [&](const Vec3& v) { return Vec3((v - v.dot(true_shading) * true_shading).normalized()); };
          ++e->anisotropic, e->phi.push_back(degrees(std::abs(in_plane(fit_lobe.axis).dot(in_plane(true_lobe.axis)))));
        }
      }
    }
  }
  auto summarise = [](const std::string& name, const Errors& e) {
    ObjectRecovery::Part p;
    p.name = name, p.texels = e.normal.size(), p.specular_texels = e.specular, p.anisotropic_texels = e.anisotropic;
    p.normal_deg_median = median(e.normal, 0.0), p.alpha_rel_median = median(e.alpha, 0.0), p.phi_deg_median = median(e.phi, 0.0);
    p.kd_de00_median = median(e.kd, 0.0);
    p.lobe_missing_fraction = e.specular ? static_cast<double>(e.missing) / static_cast<double>(e.specular) : 0.0;
    for (double d : e.kd) p.kd_de00_mean += d / static_cast<double>(e.kd.size());
    return p;
  };
  out.all = summarise("all", all);
  for (const auto& [region, e] : by_region) out.regions.push_back(summarise(region < truth.region_names.size() ? truth.region_names[region] : std::to_string(region), e));
  return out;
}

HeldOutError held_out_error(const ScanResult& scan, const WardFitSettings& model) {
  HeldOutError out;
  const SampleStore& held = scan.held_out;
  const SvbrdfFitResult& fit = scan.fit;
  if (held.texels() != fit.width * fit.height) return out;
  std::map<std::pair<std::string, std::string>, std::size_t> band_of;
  for (std::size_t b = 0; b < scan.bands.size(); ++b) band_of[{scan.bands[b].light_kind, scan.bands[b].filter}] = b;
  double diff2 = 0, measured2 = 0, variance = 0;
  std::vector<double> relative, noise;
  for (std::size_t t = 0; t < held.texels(); ++t) {
    if (fit.flag[t] != kTexelFitted) continue;
    for (const Sample& s : held.of(t)) {
      const auto it = band_of.find({held.bands[s.band].light_kind, held.bands[s.band].filter});
      if (it == band_of.end()) continue;
      const std::size_t b = it->second;
      const double predicted = ward_model_value(fit.shape[t], fit.kd[t * fit.bands + b], fit.ks[t * fit.bands + b], model, s.wi.cast<double>(), s.wo.cast<double>());
      diff2 += (predicted - s.value) * (predicted - s.value), measured2 += double(s.value) * s.value, variance += 1.0 / s.weight;
      relative.push_back(std::abs(predicted - s.value) / (s.value + 0.01)), noise.push_back(std::sqrt(1.0 / s.weight) / (s.value + 0.01));
      ++out.samples;
    }
  }
  if (measured2 > 0) out.rel_rmse = std::sqrt(diff2 / measured2), out.noise_rel_rmse = std::sqrt(variance / measured2);
  out.rel_median = median(relative, 0.0), out.noise_rel_median = median(noise, 0.0);
  return out;
}

}  // namespace spax
