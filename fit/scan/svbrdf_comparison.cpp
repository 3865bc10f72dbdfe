#include "fit/scan/svbrdf_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <map>
#include <span>

#include "fit/geometry/height_comparison.hpp"
#include "fit/svbrdf/svbrdf_material.hpp"
#include "render/material/btf_representation.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"
#include "spectral/median.hpp"

namespace spax {
namespace {

double degrees(double cosine) { return std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI; }

}  // namespace

SvbrdfComparison compare_svbrdf(const ScanResult& scan, const Material& truth, const Capture& capture, double smooth_deg) {
  const auto* true_rep = dynamic_cast<const SvbrdfWard*>(&truth.primary());
  const auto* fit_rep = dynamic_cast<const SvbrdfWard*>(&scan.material.primary());
  const auto* btf_rep = dynamic_cast<const BtfDfmfRepresentation*>(&scan.material.primary());
  if (!true_rep || (!fit_rep && !btf_rep)) throw InputError("comparison: the truth must be a Lambert + Ward SVBRDF, the scan one or a BTF");
  const HeightRaster& r = scan.geometry.raster;
  const Heightfield& hf = truth.heightfield;
  const SvbrdfFitResult& fit = scan.fit;
  const std::size_t nb = fit.bands;

  SvbrdfComparison result;
  result.smooth_deg = smooth_deg;
  const double height_rmse = compare_heights(r, hf).rmse_mm;
  const double epsilon = 1e-3 * hf.pitch();
  const auto d65 = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), true_rep->grid());
  const auto d65_fit = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), scan.material.primary().grid());
  // Band responses on the truth's grid, normalised, to give the truth's value in each fitted band.
  const Eigen::MatrixXd response = band_sensitivities(capture, scan.bands, true_rep->grid());
  std::map<std::pair<std::string, std::string>, std::size_t> band_index;
  for (std::size_t b = 0; b < scan.bands.size(); ++b) band_index[{scan.bands[b].light_kind, scan.bands[b].filter}] = b;

  struct Sums {
    SvbrdfRecovery out;
    std::vector<double> normal_err, alpha_err, phi_err, kd_err, rerender_rel;
    double diff2 = 0, truth2 = 0, measured2 = 0, floor2 = 0;
    std::map<std::uint16_t, std::array<double, 3>> region;  // per truth region: diff², truth², floor²
  } sums[2];  // smooth, all
  std::vector<double> c(2), btf_values(btf_rep ? btf_rep->basis_count() : 0);
  WardFitSettings model;
  if (fit_rep) model.variant = fit_rep->variant(), model.fresnel = fit_rep->fresnel();
  for (std::size_t t = 0; t < r.width * r.height; ++t) {
    if (fit.flag[t] != kTexelFitted || r.confidence[t] < 0.5) continue;
    const double u = (r.origin_x_mm + static_cast<double>(t % r.width) * r.pitch_mm + 0.5 * hf.extent_x()) / hf.pitch();
    const double v = (r.origin_y_mm + static_cast<double>(t / r.width) * r.pitch_mm + 0.5 * hf.extent_y()) / hf.pitch();
    if (u < 2 || v < 2 || u > static_cast<double>(hf.width()) - 3 || v > static_cast<double>(hf.height()) - 3) continue;
    const std::size_t tx = static_cast<std::size_t>(std::lround(u)), ty = static_cast<std::size_t>(std::lround(v)), tt = ty * hf.width() + tx;
    const LocalFrame surface = LocalFrame::from_normal(hf.normal_at(u, v));
    const Vec3 point(u * hf.pitch(), v * hf.pitch(), hf.height_at(u, v));
    const Eigen::Vector3f& nl = true_rep->normal[tt];
    const Vec3 true_normal = surface.to_world(Vec3(nl.x(), nl.y(), nl.z()).normalized());
    static const WardShape no_shape;  // a BTF has none
    const WardShape& shape = fit_rep ? fit.shape[t] : no_shape;
    // The scanned heightfield's frame at the texel, in which a BTF is given.
    const LocalFrame scanned = LocalFrame::from_normal(scan.material.heightfield.normal_at(static_cast<double>(t % r.width), static_cast<double>(t / r.width)));
    // Smooth: the geometric normal half a raster cell away on either axis stays within smooth_deg.
    const double half = 0.5 * r.pitch_mm / hf.pitch();
    double turn = 0;
    for (const auto& [du, dv] : {std::pair{half, 0.0}, {-half, 0.0}, {0.0, half}, {0.0, -half}})
      turn = std::max(turn, degrees(hf.normal_at(u + du, v + dv).dot(surface.normal)));
    for (int set = turn < smooth_deg ? 0 : 1; set < 2; ++set) {
    Sums& S = sums[set];
    SvbrdfRecovery& out = S.out;
    ++out.texels;
    if (fit_rep) {  // the SVBRDF's parameters against the truth's
      S.normal_err.push_back(degrees(shape.frame.col(2).dot(true_normal)));

      double ax = true_rep->alpha_x[tt], ay = true_rep->alpha_y[tt];
      const LocalFrame shading = LocalFrame::from_normal(surface.to_local(true_normal)).rotated(true_rep->phi[tt]);
      Vec3 axis = surface.to_world(shading.tangent);
      if (ax > ay) std::swap(ax, ay), axis = surface.to_world(shading.bitangent);
      double ks_mean = 0;
      for (float k : true_rep->basis(tx, ty, 1)) ks_mean += k;
      if (ks_mean / static_cast<double>(true_rep->grid().count) > 0.05) {
        ++out.specular_texels;
        S.alpha_err.push_back(std::abs(shape.alpha_x / ax - 1)), S.alpha_err.push_back(std::abs(shape.alpha_y / ay - 1));
        if (ay > 1.5 * ax) ++out.anisotropic_texels, S.phi_err.push_back(degrees(std::abs(shape.frame.col(0).dot(axis))));
      }
      const auto true_kd = true_rep->basis(tx, ty, 0);
      const auto fit_kd = fit_rep->basis(t % r.width, t / r.width, 0);
      const Eigen::Vector3d lab_true = xyz_to_lab(d65.xyz(std::vector<double>(true_kd.begin(), true_kd.end())), d65.white);
      const Eigen::Vector3d lab_fit = xyz_to_lab(d65_fit.xyz(std::vector<double>(fit_kd.begin(), fit_kd.end())), d65_fit.white);
      S.kd_err.push_back(delta_e_2000(lab_true, lab_fit));
    }

    // Held-out samples of this texel: the fit's prediction against the truth's noise-free value.
    if (scan.held_out.texels() != r.width * r.height) continue;
    for (const Sample& s : scan.held_out.of(t)) {
      const SampleBand& hb = scan.held_out.bands[s.band];
      const auto it = band_index.find({hb.light_kind, hb.filter});
      if (it == band_index.end()) continue;
      const std::size_t b = it->second;
      const Vec3 wi = s.wi.cast<double>(), wo = s.wo.cast<double>();
      const double cos_i = wi.dot(surface.normal);
      if (cos_i <= 0 || wo.dot(surface.normal) <= 0) continue;
      // Only where the true surface is lit and seen: a shadowed sample is the heightfield's
      // business (the renderer shadows with it), not the BRDF's.
      if (hf.occluded({point + epsilon * surface.normal, wi}, epsilon, 1e4) || hf.occluded({point + epsilon * surface.normal, wo}, epsilon, 1e4)) continue;
      // π f of the truth in band b (its value per cos θi).
      auto true_pi_f = [&](const Vec3& in, const Vec3& out_dir) {
        true_rep->weights(tx, ty, surface.to_local(in), surface.to_local(out_dir), c);
        double f = 0, norm = 0;
        const auto kd = true_rep->basis(tx, ty, 0), ks = true_rep->basis(tx, ty, 1);
        for (std::size_t k = 0; k < kd.size(); ++k) {
          const double w = response(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k));
          f += w * (c[0] * kd[k] + c[1] * ks[k]), norm += w;
        }
        return M_PI * f / norm;
      };
      const double true_value = true_pi_f(wi, wo) * cos_i;
      double predicted;
      if (fit_rep) {
        predicted = ward_model_value(shape, fit.kd[t * nb + b], fit.ks[t * nb + b], model, wi, wo);
      } else {  // the BTF in the scanned heightfield's frame at the texel; channel b is band b
        const LocalFrame& frame = scanned;
        const Vec3 li = frame.to_local(wi);
        btf_rep->values(t, li, frame.to_local(wo), btf_values);
        predicted = std::max(btf_values[b], 0.0) * std::max(li.z(), 0.0);
        // The truth itself tabulated on the BTF's sampling as a perfect measurement would give it
        // (its sample value over the scanned frame's cos θi), interpolated the same way.
        const DirectionWeights vw = btf_rep->view_sampling().weights(frame.to_local(wo)), lw = btf_rep->light_sampling().weights(li);
        double floor = 0;
        for (int p = 0; p < vw.count; ++p)
          for (int q = 0; q < lw.count; ++q) {
            const Vec3 dl = direction_vector(btf_rep->btf().lights[lw.index[q]]), in = frame.to_world(dl);
            const double measured = true_pi_f(in, frame.to_world(direction_vector(btf_rep->btf().views[vw.index[p]]))) * std::max(in.dot(surface.normal), 0.0);
            floor += vw.weight[p] * lw.weight[q] * measured / std::max(dl.z(), 1e-3);
          }
        floor *= std::max(li.z(), 0.0);
        S.floor2 += (floor - true_value) * (floor - true_value);
        if (!truth.regions.empty()) S.region[truth.regions[tt]][2] += (floor - true_value) * (floor - true_value);
      }
      S.diff2 += (predicted - true_value) * (predicted - true_value), S.truth2 += true_value * true_value;
      if (!truth.regions.empty()) {
        std::array<double, 3>& region = S.region[truth.regions[tt]];
        region[0] += (predicted - true_value) * (predicted - true_value), region[1] += true_value * true_value;
      }
      S.measured2 += (s.value - true_value) * (s.value - true_value);
      S.rerender_rel.push_back(std::abs(predicted - true_value) / (true_value + 0.01));
      ++out.held_out_samples;
    }
    }
  }
  if (sums[1].out.texels == 0) throw InputError("comparison: no fitted texel overlaps the truth");
  for (int set = 0; set < 2; ++set) {
    Sums& S = sums[set];
    SvbrdfRecovery& out = S.out;
    out.height_rmse_mm = height_rmse;
    out.normal_deg_median = median(S.normal_err, NAN);
    out.alpha_rel_median = median(S.alpha_err, NAN);
    out.phi_deg_median = median(S.phi_err, NAN);
    double sum = 0;
    for (double e : S.kd_err) sum += e;
    out.kd_dE00_mean = S.kd_err.empty() ? NAN : sum / static_cast<double>(S.kd_err.size());
    out.rerender_rel_rmse = S.truth2 > 0 ? std::sqrt(S.diff2 / S.truth2) : NAN;
    out.measured_rel_rmse = S.truth2 > 0 ? std::sqrt(S.measured2 / S.truth2) : NAN;
    out.sampling_floor_rel_rmse = btf_rep && S.truth2 > 0 ? std::sqrt(S.floor2 / S.truth2) : NAN;
    for (const auto& [index, sums] : S.region)
      if (sums[1] > 0 && index < truth.region_names.size())
        out.regions.push_back({truth.region_names[index], std::sqrt(sums[0] / sums[1]), btf_rep ? std::sqrt(sums[2] / sums[1]) : NAN});
    out.rerender_rel_median = median(S.rerender_rel, NAN);
  }
  result.smooth = sums[0].out, result.all = sums[1].out;
  return result;
}

SpecularColourRecovery compare_specular_colour(const ScanResult& scan, const Material& truth) {
  const auto* true_rep = dynamic_cast<const SvbrdfWard*>(&truth.primary());
  const auto* fit_rep = dynamic_cast<const SvbrdfWard*>(&scan.material.primary());
  if (!true_rep || !fit_rep) throw InputError("comparison: the specular colour needs a Lambert + Ward truth and scan");
  const HeightRaster& r = scan.geometry.raster;
  const Heightfield& hf = truth.heightfield;
  const auto d65 = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), true_rep->grid());
  const auto d65_fit = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D65"), fit_rep->grid());
  const std::vector<float>* flag = nullptr;
  for (const AuxiliaryMap& a : scan.material.auxiliary)
    if (a.name == "fit_flag") flag = &a.values;
  auto mean_and_cv = [](std::span<const float> v) {
    double sum = 0, sum2 = 0;
    for (float x : v) sum += x, sum2 += double(x) * x;
    const double n = static_cast<double>(v.size()), mean = sum / n;
    return std::pair{mean, mean > 0 ? std::sqrt(std::max(sum2 / n - mean * mean, 0.0)) / mean : 0.0};
  };
  constexpr double kLobe = 0.01;
  struct RegionSums {
    std::size_t texels = 0, lobes = 0, truth_lobes = 0;
    std::vector<double> cv, de;
  };
  std::map<std::uint16_t, RegionSums> regions;
  SpecularColourRecovery out;
  std::size_t over_half = 0, lobe_on_free = 0, border_filled = 0, inside = 0, inside_filled = 0;
  for (std::size_t y = 0; y < r.height; ++y)
    for (std::size_t x = 0; x < r.width; ++x) {
      const std::size_t t = y * r.width + x;
      const double u = (r.origin_x_mm + static_cast<double>(x) * r.pitch_mm + 0.5 * hf.extent_x()) / hf.pitch();
      const double v = (r.origin_y_mm + static_cast<double>(y) * r.pitch_mm + 0.5 * hf.extent_y()) / hf.pitch();
      if (u < 0 || v < 0 || u > static_cast<double>(hf.width() - 1) || v > static_cast<double>(hf.height() - 1)) continue;
      const std::size_t tx = static_cast<std::size_t>(std::lround(u)), ty = static_cast<std::size_t>(std::lround(v)), tt = ty * hf.width() + tx;
      const auto ks = fit_rep->basis(x, y, 1), true_ks = true_rep->basis(tx, ty, 1);
      const auto [mean, cv] = mean_and_cv(ks);
      const double true_mean = mean_and_cv(true_ks).first;
      const bool lobe = mean > kLobe, true_lobe = true_mean > kLobe;
      const bool on_border = x == 0 || y == 0 || x + 1 == r.width || y + 1 == r.height;
      const bool filled = flag && (*flag)[t] == 1.0f;
      if (on_border) ++out.border_texels, border_filled += filled;
      else ++inside, inside_filled += filled;
      if (lobe) ++out.lobe_texels, over_half += cv > 0.5;
      if (true_mean == 0) ++out.lobe_free_truth_texels, lobe_on_free += lobe;
      RegionSums& rs = regions[truth.regions.empty() ? 0 : truth.regions[tt]];
      ++rs.texels, rs.lobes += lobe, rs.truth_lobes += true_lobe;
      if (lobe) rs.cv.push_back(cv);
      if (lobe && true_lobe) {
        const Eigen::Vector3d xyz_true = d65.xyz(std::vector<double>(true_ks.begin(), true_ks.end()));
        Eigen::Vector3d xyz_fit = d65_fit.xyz(std::vector<double>(ks.begin(), ks.end()));
        if (xyz_fit.y() > 0) xyz_fit *= xyz_true.y() / xyz_fit.y();
        rs.de.push_back(delta_e_2000(xyz_to_lab(xyz_true, d65.white), xyz_to_lab(xyz_fit, d65_fit.white)));
      }
    }
  auto share = [](std::size_t part, std::size_t whole) { return whole ? static_cast<double>(part) / static_cast<double>(whole) : 0.0; };
  out.ks_cv_over_half_fraction = share(over_half, out.lobe_texels);
  out.lobe_on_lobe_free_fraction = share(lobe_on_free, out.lobe_free_truth_texels);
  out.border_filled_fraction = share(border_filled, out.border_texels), out.inside_filled_fraction = share(inside_filled, inside);
  for (auto& [index, rs] : regions) {
    if (index >= truth.region_names.size() || truth.region_names[index] == "none") continue;
    double de = 0;
    for (double e : rs.de) de += e;
    out.regions.push_back({truth.region_names[index], rs.texels, 2 * rs.truth_lobes > rs.texels, share(rs.lobes, rs.texels), median(rs.cv, 0.0),
                           rs.de.empty() ? NAN : de / static_cast<double>(rs.de.size())});
  }
  return out;
}

}  // namespace spax
