#include <catch2/catch.hpp>

#include <Eigen/SVD>
#include <random>
#include <set>

#include "render/material/builtin_materials.hpp"
#include "render/device/tac7.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/spectral_reconstruction.hpp"
#include "formats/spectra/spectra_file.hpp"
#include "test_support.hpp"

using namespace spax;

namespace {

// builtin:tac7's ten bands on the tile's grid: LED-B3 × filter × camera QE × Δλ.
Eigen::MatrixXd tac7_bands(const WavelengthGrid& grid) {
  const Capture c = tac7_capture_plan({});
  const CaptureLight* led = nullptr;
  for (const CaptureLight& l : c.lights)
    if (l.kind == "colour") led = &l;
  Eigen::MatrixXd s(static_cast<Eigen::Index>(c.filters.size()), static_cast<Eigen::Index>(grid.count));
  for (std::size_t b = 0; b < c.filters.size(); ++b)
    for (std::size_t k = 0; k < grid.count; ++k)
      s(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k)) = led->spd.at(grid[k], Extrapolation::Zero) *
          c.filters[b].transmission.at(grid[k], Extrapolation::Zero) * c.cameras[0].qe.at(grid[k], Extrapolation::Zero) * grid.step;
  return s;
}

// One kd spectrum per region of builtin:tile: its pigments, glaze, terracotta and metal.
std::vector<Eigen::VectorXd> tile_pigments(WavelengthGrid& grid) {
  const Material tile = builtin_material("tile", {128, 1, nullptr});
  const Representation& rep = tile.primary();
  grid = rep.grid();
  std::set<std::uint16_t> seen;
  std::vector<Eigen::VectorXd> out;
  for (std::size_t y = 0; y < tile.heightfield.height(); ++y)
    for (std::size_t x = 0; x < tile.heightfield.width(); ++x) {
      const std::uint16_t region = tile.regions[y * tile.heightfield.width() + x];
      if (!seen.insert(region).second) continue;
      const auto kd = rep.basis(x, y, 0);
      Eigen::VectorXd r(static_cast<Eigen::Index>(kd.size()));
      for (std::size_t k = 0; k < kd.size(); ++k) r(static_cast<Eigen::Index>(k)) = kd[k];
      out.push_back(r);
    }
  return out;
}

Eigen::Vector3d lab_of(const TristimulusWeights& w, const Eigen::VectorXd& r) {
  return xyz_to_lab(w.xyz(std::span<const double>(r.data(), static_cast<std::size_t>(r.size()))), w.white);
}

}  // namespace

TEST_CASE("spectral reconstruction: the tile's pigments from tac7's ten bands, mean ΔE00 < 1 under D65, A, F4, HP1") {
  WavelengthGrid grid;
  const std::vector<Eigen::VectorXd> pigments = tile_pigments(grid);
  REQUIRE(pigments.size() >= 5);
  const SpectralReconstruction rec(grid, tac7_bands(grid));
  std::mt19937_64 rng(1);
  std::normal_distribution<double> noise(0, 0.002);  // 0.2 % band noise, about what the HDR merge leaves
  for (const char* name : {"D65", "A", "F4", "HP1"}) {
    const auto w = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name(name), grid);
    double sum = 0, worst = 0;
    for (const Eigen::VectorXd& truth : pigments) {
      Eigen::VectorXd bands = rec.bands_of(truth);
      for (Eigen::Index b = 0; b < bands.size(); ++b) bands(b) += noise(rng);
      const Eigen::VectorXd r = rec.reconstruct(bands);
      REQUIRE(r.minCoeff() >= 0.0);
      REQUIRE(r.maxCoeff() <= 1.0);
      const double de = delta_e_2000(lab_of(w, truth), lab_of(w, r));
      sum += de, worst = std::max(worst, de);
    }
    INFO(name << ": mean ΔE00 " << sum / pigments.size() << ", worst " << worst << " over " << pigments.size() << " spectra");
    CHECK(sum / pigments.size() < 1.0);
  }
}

TEST_CASE("spectral reconstruction: bounds hold, smooth spectra are near exact, expected error follows the noise") {
  WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);
  const SpectralReconstruction rec(grid, tac7_bands(grid));
  // A constant reflectance is reproduced (the prior does not penalise it).
  const Eigen::VectorXd flat = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(grid.count), 0.4);
  CHECK((rec.reconstruct(rec.bands_of(flat)) - flat).cwiseAbs().maxCoeff() < 1e-6);
  // Out-of-range readings are held in [0, 1].
  const Eigen::VectorXd high = rec.reconstruct(Eigen::VectorXd::Constant(10, 1.3));
  CHECK(high.maxCoeff() <= 1.0);
  CHECK(high.minCoeff() == Approx(1.0));
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(10, 0.01), e1 = rec.expected_error(sigma), e2 = rec.expected_error(2 * sigma);
  CHECK((e2 - 2 * e1).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(e1.maxCoeff() > 0);
  CHECK_THROWS_AS(rec.reconstruct(Eigen::VectorXd::Zero(3)), InputError);
  CHECK_THROWS_AS(SpectralReconstruction(grid, Eigen::MatrixXd::Zero(2, static_cast<Eigen::Index>(grid.count))), InputError);
  SpectralReconstruction pca = rec;
  CHECK_THROWS_WITH(pca.use_pca_prior(Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(grid.count), 4), 4), Catch::Matchers::Contains("4 PCA components from 4"));
  CHECK_THROWS_AS(pca.use_pca_prior(Eigen::MatrixXd::Ones(3, 4), 2), InputError);
}

TEST_CASE("spectral reconstruction: a PCA prior pulls toward its subspace; measured against smoothness alone") {
  const WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);
  const SpectralTable tcs = read_spectra(test::source_path("data/cie_tcs_5nm.csv"));
  Eigen::MatrixXd training(static_cast<Eigen::Index>(grid.count), static_cast<Eigen::Index>(tcs.size()));
  for (std::size_t j = 0; j < tcs.size(); ++j)
    for (std::size_t k = 0; k < grid.count; ++k)
      training(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = tcs.spectrum(j).at(grid[k], Extrapolation::Clamp);
  const SpectralReconstruction smooth(grid, tac7_bands(grid));
  SpectralReconstruction pca = smooth;
  pca.use_pca_prior(training, 4, 10.0);
  // A spectrum inside the 4-component subspace (mean + a mix of the training spectra's first
  // directions, through the training set itself): the prior's reconstruction is closer in L2.
  const Eigen::VectorXd mean = training.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(training.colwise() - mean, Eigen::ComputeThinU);
  const Eigen::VectorXd inside = mean + 0.3 * svd.matrixU().col(0) - 0.2 * svd.matrixU().col(2);
  REQUIRE(inside.minCoeff() > 0);
  const Eigen::VectorXd bands = smooth.bands_of(inside);
  CHECK((pca.reconstruct(bands) - inside).norm() < 0.5 * (smooth.reconstruct(bands) - inside).norm());

  // Measured, not asserted: on the TCS themselves, each left out of a 6-component prior, the
  // prior does worse than smoothness alone under F4 (ΔE00 0.29 against 0.12), as it does on the
  // tile's pigments; a prior helps only with a training set that represents the objects.
  const auto f4 = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("F4"), grid);
  double plain = 0, with_prior = 0;
  for (std::size_t held = 0; held < tcs.size(); ++held) {
    Eigen::MatrixXd others(training.rows(), training.cols() - 1);
    for (Eigen::Index j = 0, col = 0; j < training.cols(); ++j)
      if (static_cast<std::size_t>(j) != held) others.col(col++) = training.col(j);
    SpectralReconstruction loo = smooth;
    loo.use_pca_prior(others, 6, 0.01);
    const Eigen::VectorXd truth = training.col(static_cast<Eigen::Index>(held)), b = smooth.bands_of(truth);
    plain += delta_e_2000(lab_of(f4, truth), lab_of(f4, smooth.reconstruct(b)));
    with_prior += delta_e_2000(lab_of(f4, truth), lab_of(f4, loo.reconstruct(b)));
  }
  WARN("F4, TCS left out one at a time: mean ΔE00 " << plain / tcs.size() << " with smoothness, " << with_prior / tcs.size() << " with a PCA prior");
}

TEST_CASE("one band (a monochrome camera under white light) reconstructs the flat spectrum of its value") {
  const WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);
  const Eigen::MatrixXd bands = tac7_bands(grid).colwise().sum();  // every filter at once: one broad band
  const SpectralReconstruction r(grid, bands);
  for (double v : {0.05, 0.37, 0.9}) {
    const Eigen::VectorXd s = r.reconstruct(Eigen::VectorXd::Constant(1, v));
    CHECK(s.minCoeff() == Approx(v).margin(1e-6));
    CHECK(s.maxCoeff() == Approx(v).margin(1e-6));
  }
}
