#include <catch2/catch.hpp>

#include "spectral/error.hpp"
#include "spectral/spectral_table.hpp"
#include "spectral/spectrum.hpp"

using namespace spax;

TEST_CASE("WavelengthGrid parses START:END:STEP and refuses bad grids") {
  const WavelengthGrid g = WavelengthGrid::parse("380:780:10");
  CHECK(g.start == 380);
  CHECK(g.step == 10);
  CHECK(g.count == 41);
  CHECK(g.end() == 780);
  CHECK(g.to_string() == "380:780:10");
  CHECK_THROWS_AS(WavelengthGrid::parse("380:781:10"), InputError);
  CHECK_THROWS_AS(WavelengthGrid::parse("380:780"), InputError);
  CHECK_THROWS_AS(WavelengthGrid::parse("380:780:0"), InputError);
  CHECK_THROWS_AS(WavelengthGrid::parse("780:380:5"), InputError);
  CHECK_THROWS_AS(WavelengthGrid::parse("a:b:c"), InputError);
}

TEST_CASE("linear resampling reproduces lines and follows the extrapolation rule") {
  const WavelengthGrid coarse = WavelengthGrid::range(400, 700, 50);
  std::vector<double> v;
  for (std::size_t i = 0; i < coarse.count; ++i) v.push_back(2.0 * coarse[i] - 100.0);
  const Spectrum s(coarse, v);
  const Spectrum fine = s.resampled(WavelengthGrid::range(400, 700, 1), Extrapolation::Clamp);
  for (std::size_t i = 0; i < fine.size(); ++i) CHECK(fine[i] == Approx(2.0 * fine.wavelength(i) - 100.0).epsilon(1e-14));
  CHECK(s.at(300, Extrapolation::Clamp) == 700.0);
  CHECK(s.at(800, Extrapolation::Clamp) == 1300.0);
  CHECK(s.at(300, Extrapolation::Zero) == 0.0);
  CHECK(s.at(700, Extrapolation::Zero) == 1300.0);  // the end point itself is data, not extrapolation
  CHECK(s.at(425, Extrapolation::Zero) == Approx(750.0));

  const SampledSpectrum irregular{"x", {400, 410, 450}, {1, 2, 6}};
  CHECK(irregular.at(405, Extrapolation::Zero) == Approx(1.5));
  CHECK(irregular.at(440, Extrapolation::Zero) == Approx(5.0));
  CHECK(irregular.at(460, Extrapolation::Clamp) == 6.0);
}

TEST_CASE("spectrum arithmetic is element-wise and refuses mismatched grids") {
  const WavelengthGrid g = WavelengthGrid::range(400, 420, 10);
  const Spectrum a(g, {1, 2, 3}), b(g, {4, 5, 6});
  const Spectrum sum = a + b, product = a * b, quotient = b / a, scaled = 2.0 * a;
  CHECK(sum[2] == 9);
  CHECK(product[1] == 10);
  CHECK(quotient[0] == 4);
  CHECK(scaled[2] == 6);
  CHECK((b - a).sum() == 9);
  const Spectrum other(WavelengthGrid::range(400, 440, 20), {1, 1, 1});
  CHECK_THROWS(a + other);
}
