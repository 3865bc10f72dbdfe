#include <catch2/catch.hpp>

#include <filesystem>
#include <random>

#include "formats/spectra/cgats.hpp"
#include "formats/base/text_lines.hpp"
#include "render/device/tac7.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/camera/colour_correction.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/spectral_reconstruction.hpp"
#include "spectral/upsampling.hpp"

using namespace spax;

namespace {

const char* kColorChecker = "/usr/share/color/argyll/ref/ColorChecker.cie";  // Debian argyll-ref, installed by scripts/setup

// builtin:tac7's ten bands: LED-B3 × filter × QE × Δλ on the grid.
Eigen::MatrixXd tac7_bands(const WavelengthGrid& grid) {
  const Capture c = tac7_capture_plan({});
  Eigen::MatrixXd s(static_cast<Eigen::Index>(c.filters.size()), static_cast<Eigen::Index>(grid.count));
  for (std::size_t b = 0; b < c.filters.size(); ++b)
    for (std::size_t k = 0; k < grid.count; ++k)
      s(static_cast<Eigen::Index>(b), static_cast<Eigen::Index>(k)) = c.lights.back().spd.at(grid[k], Extrapolation::Zero) *
          c.filters[b].transmission.at(grid[k], Extrapolation::Zero) * c.cameras[0].qe.at(grid[k], Extrapolation::Zero) * grid.step;
  return s;
}

}  // namespace

TEST_CASE("colour calibration: ColorChecker.cie reference, tac7 bands → XYZ matrix, ΔE00 per patch") {
  REQUIRE(std::filesystem::exists(kColorChecker));
  const WavelengthGrid grid = WavelengthGrid::range(380, 780, 10);
  const auto d50 = TristimulusWeights::for_reflectance(Observer::cie1931(), illuminant_by_name("D50"), grid);
  const ChartReference chart = chart_reference_from_cgats(parse_cgats(detail::read_text_file(kColorChecker), kColorChecker), kColorChecker, d50.white);
  REQUIRE(chart.names.size() == 24);
  CHECK(chart.names.front() == "A01");
  // The reference goes back to its own L*a*b* exactly.
  CHECK(xyz_to_lab(chart.xyz[0], d50.white).x() == Approx(37.99).margin(1e-9));

  // A virtual chart: smooth spectra with the reference colours under D50 (Jakob–Hanika in
  // Rec.2020, where all 24 lie inside the gamut), measured in tac7's bands with 0.2 % noise.
  const RgbSpace& wide = RgbSpace::by_name("rec2020");
  const RgbUpsampler upsampler(ReflectanceToRgb::make(wide, d50));
  const Eigen::Vector3d white_rgb = wide.from_xyz * d50.white / 100;
  const Eigen::MatrixXd sensitivity = tac7_bands(grid);
  const SpectralReconstruction reconstruction(grid, sensitivity);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.002);
  Eigen::MatrixXd bands(24, 10), reference(24, 3);
  double spectral_route = 0;
  for (std::size_t i = 0; i < 24; ++i) {
    const Eigen::Vector3d rgb = (wide.from_xyz * chart.xyz[i] / 100).cwiseQuotient(white_rgb);
    REQUIRE(rgb.minCoeff() > 0);
    REQUIRE(rgb.maxCoeff() < 1);
    const Spectrum r = upsampler.fit(rgb).spectrum.to_spectrum(grid);
    Eigen::VectorXd rho(static_cast<Eigen::Index>(grid.count));
    for (std::size_t k = 0; k < grid.count; ++k) rho(static_cast<Eigen::Index>(k)) = r[k];
    const Eigen::Vector3d truth = d50.xyz(std::span<const double>(rho.data(), grid.count));
    CHECK(delta_e_2000(xyz_to_lab(truth, d50.white), xyz_to_lab(chart.xyz[i], d50.white)) < 0.01);
    Eigen::VectorXd b = reconstruction.bands_of(rho);
    for (Eigen::Index k = 0; k < b.size(); ++k) b(k) += noise(rng);
    bands.row(static_cast<Eigen::Index>(i)) = b.transpose();
    reference.row(static_cast<Eigen::Index>(i)) = chart.xyz[i].transpose();
    // The other route: reconstruct the spectrum, then integrate.
    const Eigen::VectorXd back = reconstruction.reconstruct(b);
    spectral_route += delta_e_2000(xyz_to_lab(d50.xyz(std::span<const double>(back.data(), grid.count)), d50.white), xyz_to_lab(chart.xyz[i], d50.white));
  }
  const ColourCorrection fit = fit_colour_correction(bands, reference, d50.white);
  INFO("matrix: mean ΔE00 " << fit.mean() << " (max " << fit.max() << "), held out " << fit.mean_held_out() << "; reconstruction route "
                            << spectral_route / 24);
  CHECK(fit.delta_e.size() == 24);
  // Measured: 0.28 (max 0.97), held out 0.54; through the reconstruction 0.39.
  CHECK(fit.mean() < 0.5);
  CHECK(fit.mean_held_out() < 0.8);
  CHECK(spectral_route / 24 < 0.6);
  CHECK(fit.mean() <= fit.mean_held_out());
}

TEST_CASE("colour calibration: refused input") {
  const Eigen::Vector3d white(96.42, 100, 82.52);
  CHECK_THROWS_WITH(fit_colour_correction(Eigen::MatrixXd::Ones(5, 10), Eigen::MatrixXd::Ones(5, 3), white), Catch::Matchers::Contains("5 patches cannot fix a matrix on 10 bands"));
  CHECK_THROWS_WITH(fit_colour_correction(Eigen::MatrixXd::Ones(20, 3), Eigen::MatrixXd::Ones(19, 3), white), Catch::Matchers::Contains("20 measured patches but 19"));
  const std::string no_colour = "CGATS.17\nNUMBER_OF_FIELDS 2\nBEGIN_DATA_FORMAT\nSAMPLE_ID RGB_R\nEND_DATA_FORMAT\nNUMBER_OF_SETS 1\nBEGIN_DATA\nA1 3\nEND_DATA\n";
  CHECK_THROWS_WITH(chart_reference_from_cgats(parse_cgats(no_colour, "x.cie"), "x.cie", white), Catch::Matchers::Contains("x.cie: no XYZ_X"));
  const std::string bad = "CGATS.17\nNUMBER_OF_FIELDS 4\nBEGIN_DATA_FORMAT\nSAMPLE_ID LAB_L LAB_A LAB_B\nEND_DATA_FORMAT\nNUMBER_OF_SETS 1\nBEGIN_DATA\nA1 50 x 0\nEND_DATA\n";
  CHECK_THROWS_WITH(chart_reference_from_cgats(parse_cgats(bad, "y.cie"), "y.cie", white), Catch::Matchers::Contains("y.cie:8: field LAB_A: 'x'"));
}
