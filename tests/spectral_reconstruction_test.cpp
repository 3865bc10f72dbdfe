#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "render/builtin_materials.hpp"
#include "render/tac7.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/spectral_reconstruction.hpp"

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
}
