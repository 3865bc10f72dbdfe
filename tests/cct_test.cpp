#include <catch2/catch.hpp>

#include "spectral/cct.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/illuminant.hpp"

using namespace spax;

static Eigen::Vector2d xy_of(const SampledSpectrum& s) {
  const Eigen::Vector3d xyY = xyz_to_xyY(emission_xyz(Observer::cie1931(), s, WavelengthGrid::range(360, 830, 1)));
  return {xyY.x(), xyY.y()};
}

TEST_CASE("CCT of a blackbody is its temperature, with Duv 0") {
  for (double t : {1500.0, 2856.0, 4000.0, 6500.0, 10000.0, 25000.0}) {
    const ColorTemperature c = correlated_color_temperature(xy_of(blackbody(t)));
    CHECK(c.cct == Approx(t).epsilon(2e-4));
    CHECK(std::abs(c.duv) < 2e-5);
  }
}

TEST_CASE("CCT of D65 and F2 as published") {
  // D65: 6504 K, Duv +0.0032; CIE 015 gives F2 (FL2) 4230 K.
  const ColorTemperature d65 = correlated_color_temperature(xy_of(illuminant_by_name("D65")));
  CHECK(d65.cct == Approx(6504).margin(4));
  CHECK(d65.duv == Approx(0.0032).margin(2e-4));
  CHECK(correlated_color_temperature(xy_of(illuminant_by_name("F2"))).cct == Approx(4230).margin(10));
  CHECK(correlated_color_temperature({0.5, 0.36}).duv < 0);  // below the locus is negative
}
