#include "fit/dichromatic/dichromatic_material.hpp"

#include <algorithm>

#include "fit/dichromatic/dichromatic_fit.hpp"
#include "fit/svbrdf/photometric_stereo.hpp"
#include "fit/svbrdf/texel_maps.hpp"
#include "render/material/dichromatic.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"
#include "spectral/spectral_reconstruction.hpp"

namespace spax {

Material dichromatic_material(const SampleStore& store, const HeightRaster& raster, const Eigen::MatrixXd& sensitivities, const WavelengthGrid& grid,
                              std::vector<std::uint8_t>& flags) {
  const std::size_t w = raster.width, h = raster.height, texels = w * h, nb = store.bands.size();
  if (store.texels() != texels || nb == 0) throw std::invalid_argument("dichromatic_material: the store does not match the raster");
  const std::uint16_t white = white_band(store.bands);
  const PhotometricNormals ps = photometric_stereo(store, white);
  const DichromaticFit shape = fit_dichromatic(store, ps, white);
  std::vector<DichromaticFit> per_band;
  for (std::size_t b = 0; b < nb; ++b) per_band.push_back(b == white ? shape : fit_dichromatic(store, ps, static_cast<std::uint16_t>(b), 0.05, &shape.ke));

  flags.assign(texels, kTexelUnseen);
  for (std::size_t t = 0; t < texels; ++t)
    if (ps.solved[t] && shape.solved[t]) flags[t] = kTexelFitted;
  std::vector<std::uint8_t> fitted(texels);
  for (std::size_t t = 0; t < texels; ++t) fitted[t] = flags[t] == kTexelFitted;
  const std::vector<std::int64_t> source = nearest_source(w, h, fitted);
  if (texels == 0 || source[0] < 0) throw InputError("dichromatic fit: no texel could be fitted (no texel was lit and seen often enough)");

  Material m;
  m.heightfield = Heightfield(w, h, raster.pitch_mm, raster.height_mm);
  auto d = std::make_shared<DichromaticBlinnPhong>(w, h, grid);
  const SpectralReconstruction reconstruction(grid, sensitivities);
  parallel_for(texels, [&](std::size_t b, std::size_t e) {
    Eigen::VectorXd kd(static_cast<Eigen::Index>(nb)), ks(static_cast<Eigen::Index>(nb));
    for (std::size_t t = b; t < e; ++t) {
      const std::size_t s = static_cast<std::size_t>(source[t]);
      for (std::size_t k = 0; k < nb; ++k)
        kd(static_cast<Eigen::Index>(k)) = per_band[k].kd[s], ks(static_cast<Eigen::Index>(k)) = per_band[k].ks[s];
      // Ks is a BRDF value (sr⁻¹), often above 1: reconstructed as a shape in [0, 1] times its peak.
      const double peak = std::max(ks.maxCoeff(), 1e-12);
      const Eigen::VectorXd kd_spectrum = reconstruction.reconstruct(kd), ks_spectrum = reconstruction.reconstruct(ks / peak) * peak;
      for (std::size_t k = 0; k < grid.count; ++k)
        d->kd[t * grid.count + k] = static_cast<float>(kd_spectrum(static_cast<Eigen::Index>(k))),
                               d->ks[t * grid.count + k] = static_cast<float>(ks_spectrum(static_cast<Eigen::Index>(k)));
      d->exponent[t] = shape.ke[s];
      d->normal[t] = surface_shading(m.heightfield, t, ps.normal[s].cast<double>(), Eigen::Vector3d::UnitX()).normal;
    }
  });
  d->validate();
  m.representations.push_back(d);
  std::vector<float> flag(flags.begin(), flags.end());
  m.auxiliary.push_back({"fit_flag", "0 fitted, 2 unseen (nearest fitted texel)", std::move(flag)});
  m.metadata["origin_mm"] = std::to_string(raster.origin_x_mm) + " " + std::to_string(raster.origin_y_mm);
  return m;
}

}  // namespace spax
