#include "fit/measured/brdf_material.hpp"

#include <memory>
#include <stdexcept>

#include "render/material/dichromatic.hpp"
#include "render/material/svbrdf_ward.hpp"
#include "spectral/linear_basis.hpp"

namespace spax {

Eigen::MatrixXd channel_spectra(const std::vector<std::string>& channels, const std::vector<double>& wavelengths, const WavelengthGrid& grid) {
  if (!wavelengths.empty()) return hat_basis(wavelengths, grid);
  if (channels.size() == 3 && channels[0] == "R" && channels[1] == "G" && channels[2] == "B") return srgb_channel_basis(grid);
  if (channels.size() == 1) return Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(grid.count), 1);
  throw std::invalid_argument("channel_spectra: channels are neither bands, R G B, nor one Y");
}

Material brdf_fit_material(const BrdfFit& fit, const Eigen::MatrixXd& spectra, const WavelengthGrid& grid, const std::string& name, std::size_t size) {
  const auto nc = static_cast<Eigen::Index>(fit.kd.size());
  if (spectra.cols() != nc || spectra.rows() != static_cast<Eigen::Index>(grid.count)) throw std::invalid_argument("brdf_fit_material: spectra do not match the fit");
  const Eigen::VectorXd kd = spectra * Eigen::Map<const Eigen::VectorXd>(fit.kd.data(), nc);
  const Eigen::VectorXd ks = spectra * Eigen::Map<const Eigen::VectorXd>(fit.ks.data(), nc);
  Material m;
  m.name = name;
  m.heightfield = Heightfield(size, size, 1.0, std::vector<float>(size * size, 0.0f));
  std::shared_ptr<LambertLobeMaps> maps;
  if (fit.options.model == BrdfModel::BlinnPhong) {
    auto d = std::make_shared<DichromaticBlinnPhong>(size, size, grid);
    for (std::size_t t = 0; t < size * size; ++t) d->exponent[t] = static_cast<float>(fit.exponent);
    maps = d;
  } else {
    auto s = std::make_shared<SvbrdfWard>(size, size, grid, fit.options.variant, fit.options.fresnel);
    for (std::size_t t = 0; t < size * size; ++t) {
      s->alpha_x[t] = static_cast<float>(fit.alpha_x), s->alpha_y[t] = static_cast<float>(fit.alpha_y);
      s->phi[t] = static_cast<float>(fit.phi), s->f0[t] = static_cast<float>(fit.options.fresnel ? fit.f0 : 0.04);
    }
    maps = s;
  }
  for (std::size_t t = 0; t < size * size; ++t)
    for (std::size_t k = 0; k < grid.count; ++k)
      maps->kd[t * grid.count + k] = static_cast<float>(std::max(kd(static_cast<Eigen::Index>(k)), 0.0)),
                                  maps->ks[t * grid.count + k] = static_cast<float>(std::max(ks(static_cast<Eigen::Index>(k)), 0.0));
  if (auto* s = dynamic_cast<SvbrdfWard*>(maps.get())) s->validate();
  if (auto* d = dynamic_cast<DichromaticBlinnPhong*>(maps.get())) d->validate();
  m.representations.push_back(maps);
  m.regions.assign(size * size, 1);
  m.region_names = {"none", name};
  return m;
}

}  // namespace spax
