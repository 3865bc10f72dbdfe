#include "fit/svbrdf/svbrdf_material.hpp"

#include <cmath>

#include "fit/svbrdf/spatial_outliers.hpp"
#include "fit/svbrdf/texel_maps.hpp"
#include "render/device/band_response.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"
#include "spectral/spectral_reconstruction.hpp"

namespace spax {

Eigen::MatrixXd band_sensitivities(const Capture& capture, const std::vector<SampleBand>& bands, const WavelengthGrid& grid) {
  if (capture.cameras.empty()) throw InputError("capture: no camera");
  Eigen::MatrixXd rows(static_cast<Eigen::Index>(bands.size()), static_cast<Eigen::Index>(grid.count));
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const CaptureLight* light = nullptr;
    for (const CaptureLight& l : capture.lights)
      if (l.kind == bands[b].light_kind && !light) light = &l;
    if (!light) throw InputError("capture: no " + bands[b].light_kind + " light for band " + std::to_string(b));
    const CaptureFilter* filter = bands[b].filter.empty() ? nullptr : &capture_item(capture.filters, bands[b].filter, "filter");
    const std::vector<double> r = band_response(light->spd, filter, capture.cameras.front().qe, grid);
    for (std::size_t k = 0; k < grid.count; ++k) rows(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k)) = r[k];
  }
  return rows;
}

Material svbrdf_material(const SvbrdfFitResult& fit, const HeightRaster& raster, const Eigen::MatrixXd& sensitivities, const WardFitSettings& model,
                         const WavelengthGrid& grid, bool fill_outliers) {
  const std::size_t w = raster.width, h = raster.height, texels = w * h, nb = fit.bands;
  if (fit.width != w || fit.height != h || static_cast<std::size_t>(sensitivities.rows()) != nb) throw std::invalid_argument("svbrdf_material: the fit does not match the raster");
  // Texels fitted (flag 0) or filled from their cluster (1) keep their own values; unseen ones
  // and spatial outliers take the nearest such texel's.
  std::vector<std::uint8_t> has(texels, 0);
  for (std::size_t t = 0; t < texels; ++t) has[t] = fit.flag[t] == kTexelFitted || fit.flag[t] == kTexelFilled;
  std::vector<std::int64_t> source = nearest_source(w, h, has);
  if (texels == 0 || source[0] < 0) throw InputError("SVBRDF fit: no texel could be fitted (no texel was lit and seen often enough)");

  Material m;
  m.heightfield = Heightfield(w, h, raster.pitch_mm, raster.height_mm);
  auto svbrdf = std::make_shared<SvbrdfWard>(w, h, grid, model.variant, model.fresnel);
  const SpectralReconstruction reconstruction(grid, sensitivities);
  const auto fill = [&](const std::vector<std::uint8_t>* only) {
    parallel_for(texels, [&](std::size_t b, std::size_t e) {
      Eigen::VectorXd kd(static_cast<Eigen::Index>(nb)), ks(static_cast<Eigen::Index>(nb));
      for (std::size_t t = b; t < e; ++t) {
        if (only && !(*only)[t]) continue;
        const std::size_t s = static_cast<std::size_t>(source[t]);
        const bool outside = fit.flag[t] == kTexelOutside;
        for (std::size_t k = 0; k < nb; ++k)
          kd(static_cast<Eigen::Index>(k)) = outside ? 0.0 : fit.kd[s * nb + k], ks(static_cast<Eigen::Index>(k)) = outside ? 0.0 : fit.ks[s * nb + k];
        // A neutral lobe's ks is the same in every band, and so at every wavelength: exactly flat,
        // not the reconstruction's smoothest spectrum through equal band values.
        const bool neutral = !outside && !fit.lobe.empty() && fit.lobe[s] == static_cast<std::uint8_t>(LobeColour::neutral);
        const Eigen::VectorXd kd_spectrum = reconstruction.reconstruct(kd);
        const Eigen::VectorXd ks_spectrum = neutral ? Eigen::VectorXd::Constant(static_cast<Eigen::Index>(grid.count), ks.mean()) : reconstruction.reconstruct(ks);
        for (std::size_t k = 0; k < grid.count; ++k)
          svbrdf->kd[t * grid.count + k] = static_cast<float>(kd_spectrum(static_cast<Eigen::Index>(k))),
                                      svbrdf->ks[t * grid.count + k] = static_cast<float>(ks_spectrum(static_cast<Eigen::Index>(k)));
        const WardShape& shape = fit.shape[s];
        svbrdf->alpha_x[t] = static_cast<float>(shape.alpha_x), svbrdf->alpha_y[t] = static_cast<float>(shape.alpha_y);
        svbrdf->f0[t] = static_cast<float>(model.fresnel ? shape.f0 : 0.04);
        const SurfaceShading shading = outside ? surface_shading(m.heightfield, t, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX())
                                               : surface_shading(m.heightfield, t, shape.frame.col(2), shape.frame.col(0));
        svbrdf->normal[t] = shading.normal, svbrdf->phi[t] = shading.phi;
      }
    });
  };
  fill(nullptr);
  std::vector<float> flag(texels);
  for (std::size_t t = 0; t < texels; ++t) flag[t] = fit.flag[t];
  const std::vector<std::uint8_t> outlier = spatial_outliers(*svbrdf, has, has);
  for (std::size_t t = 0; t < texels; ++t)
    if (outlier[t]) has[t] = 0, flag[t] = kTexelSpatialOutlier;
  if (fill_outliers) {
    source = nearest_source(w, h, has);
    if (source[0] >= 0) fill(&outlier);
  }
  svbrdf->validate();
  m.representations.push_back(svbrdf);
  std::vector<float> residual(texels), iterations(texels), cluster(texels);
  for (std::size_t t = 0; t < texels; ++t) residual[t] = fit.rel_rms[t], iterations[t] = fit.iterations[t], cluster[t] = static_cast<float>(fit.cluster[t]);
  m.auxiliary.push_back({"fit_residual", "RMS relative residual of the texel's samples", std::move(residual)});
  m.auxiliary.push_back({"fit_iterations", "Levenberg-Marquardt iterations (0: not fitted itself)", std::move(iterations)});
  m.auxiliary.push_back({"fit_flag", "0 fitted, 1 filled from its cluster (own fit failed), 2 unseen (too few samples: never lit or seen, or every pixel that sees it reaches past the raster's edge; the nearest fitted texel's values), 3 outside the object (black), 4 agrees with none of its 8 neighbours (kept as fitted unless filled from the nearest texel that is not one)", std::move(flag)});
  m.auxiliary.push_back({"fit_cluster", "appearance cluster (-1: none)", std::move(cluster)});
  if (!fit.lobe.empty()) {
    std::vector<float> lobe(texels);
    for (std::size_t t = 0; t < texels; ++t) lobe[t] = fit.flag[t] == kTexelOutside ? 0.0f : static_cast<float>(fit.lobe[static_cast<std::size_t>(source[t] >= 0 ? source[t] : 0)]);
    m.auxiliary.push_back({"fit_lobe", "the lobe the texel's samples support (BIC): 0 none (Lambert), 1 neutral (one ks for every band, a dielectric), 2 coloured (ks per band, a conductor)", std::move(lobe)});
  }
  m.metadata["origin_mm"] = std::to_string(raster.origin_x_mm) + " " + std::to_string(raster.origin_y_mm);
  return m;
}

}  // namespace spax
