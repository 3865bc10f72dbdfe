// ASTM E308-15 weighting factors from ASTM E2022-11's construction: the printed tables
// reproduced to their printed digits, and the identities the construction rests on.
#include <catch2/catch.hpp>

#include <cmath>

#include "spectral/astm_weights.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "spectral/observer.hpp"

using namespace spax;

namespace {

// ASTM E308-15 Table 5 values (3 decimals, 360-830 nm), as colour-science's tests of
// tristimulus_weighting_factors_ASTME2022 quote them (colour/colorimetry/tests/test_tristimulus_values.py).
const double kA1964At10[48][3] = {
    {-0.000, -0.000, -0.000}, {-0.000, -0.000, -0.000}, {-0.000, -0.000, -0.000}, {0.002, 0.000, 0.008},   {0.025, 0.003, 0.110},
    {0.134, 0.014, 0.615},    {0.377, 0.039, 1.792},    {0.686, 0.084, 3.386},    {0.964, 0.156, 4.944},   {1.080, 0.259, 5.806},
    {1.006, 0.424, 5.812},    {0.731, 0.696, 4.919},    {0.343, 1.082, 3.300},    {0.078, 1.616, 1.973},   {0.022, 2.422, 1.152},
    {0.218, 3.529, 0.658},    {0.750, 4.840, 0.382},    {1.642, 6.100, 0.211},    {2.842, 7.250, 0.102},   {4.336, 8.114, 0.032},
    {6.200, 8.758, 0.001},    {8.262, 8.988, -0.000},   {10.227, 8.760, 0.000},   {11.945, 8.304, 0.000},  {12.746, 7.468, 0.000},
    {12.337, 6.323, 0.000},   {10.817, 5.033, 0.000},   {8.560, 3.744, 0.000},    {6.014, 2.506, 0.000},   {3.887, 1.560, 0.000},
    {2.309, 0.911, 0.000},    {1.276, 0.499, 0.000},    {0.666, 0.259, 0.000},    {0.336, 0.130, 0.000},   {0.166, 0.065, 0.000},
    {0.082, 0.032, 0.000},    {0.040, 0.016, 0.000},    {0.020, 0.008, 0.000},    {0.010, 0.004, 0.000},   {0.005, 0.002, 0.000},
    {0.003, 0.001, 0.000},    {0.001, 0.001, 0.000},    {0.001, 0.000, 0.000},    {0.000, 0.000, 0.000},   {0.000, 0.000, 0.000},
    {0.000, 0.000, 0.000},    {0.000, 0.000, 0.000},    {0.000, 0.000, 0.000}};
const double kD65At20[24][3] = {
    {-0.001, -0.000, -0.005}, {-0.008, -0.000, -0.039}, {0.179, 0.002, 0.829},   {2.542, 0.071, 12.203}, {6.670, 0.453, 33.637},
    {6.333, 1.316, 36.334},   {2.213, 2.933, 18.278},   {0.052, 6.866, 5.543},   {1.348, 14.106, 1.611}, {5.767, 18.981, 0.382},
    {11.301, 18.863, 0.068},  {16.256, 15.455, 0.025},  {17.933, 10.699, 0.013}, {14.020, 6.277, 0.003}, {7.057, 2.743, 0.000},
    {2.527, 0.927, -0.000},   {0.670, 0.242, -0.000},   {0.140, 0.050, 0.000},   {0.035, 0.013, 0.000},  {0.008, 0.003, 0.000},
    {0.002, 0.001, 0.000},    {0.000, 0.000, 0.000},    {0.000, 0.000, 0.000},   {0.000, 0.000, 0.000}};
// The same adjusted to data at 400-700 nm (E308: weights outside added to the end ones), with
// the end weights summed from the rounded values above.
const double kD65At20From400To700[16][3] = {
    {0.170, 0.002, 0.785},  {2.542, 0.071, 12.203}, {6.670, 0.453, 33.637}, {6.333, 1.316, 36.334}, {2.213, 2.933, 18.278}, {0.052, 6.866, 5.543},
    {1.348, 14.106, 1.611}, {5.767, 18.981, 0.382}, {11.301, 18.863, 0.068}, {16.256, 15.455, 0.025}, {17.933, 10.699, 0.013}, {14.020, 6.277, 0.003},
    {7.057, 2.743, 0.000},  {2.527, 0.927, -0.000}, {0.670, 0.242, -0.000}, {0.185, 0.067, 0.000}};

// CIE illuminant A at 1 nm from its defining formula (CIE 015:2018 eq. 3.1), as E2022 asks.
SampledSpectrum illuminant_a_1nm() {
  SampledSpectrum a{"A", {}, {}};
  const double c2 = 1.435e7;
  for (int l = 300; l <= 830; ++l) {
    a.wavelengths.push_back(l);
    a.values.push_back(100 * std::pow(560.0 / l, 5) * (std::exp(c2 / (2848 * 560.0)) - 1) / (std::exp(c2 / (2848.0 * l)) - 1));
  }
  return a;
}

// Each weight rounded to 3 decimals is the printed one; `margin` allows for a table whose end
// weights are sums of rounded printed values (each off by up to 0.0005).
template <std::size_t N>
void check_printed(const MeasuredIntervalWeights& w, const double (&table)[N][3], double margin = 1e-9) {
  REQUIRE(w.wavelengths.size() == N);
  for (std::size_t i = 0; i < N; ++i) {
    INFO(w.wavelengths[i] << " nm");
    const double m = i == 0 || i + 1 == N ? margin : 1e-9;
    CHECK(std::round(w.x[i] * 1000) / 1000 == Approx(table[i][0]).margin(m));
    CHECK(std::round(w.y[i] * 1000) / 1000 == Approx(table[i][1]).margin(m));
    CHECK(std::round(w.z[i] * 1000) / 1000 == Approx(table[i][2]).margin(m));
  }
}

}  // namespace

TEST_CASE("ASTM E308 weights: Table 5's A (1964, 10 nm) and D65 (1931, 20 nm) to their printed digits, and D65 at 400-700 nm") {
  check_printed(astm_e308_weights(Observer::cie1964(), illuminant_a_1nm(), 360, 830, 10), kA1964At10);
  check_printed(astm_e308_weights(Observer::cie1931(), illuminant_by_name("D65"), 360, 820, 20), kD65At20);
  check_printed(astm_e308_weights(Observer::cie1931(), illuminant_by_name("D65"), 400, 700, 20), kD65At20From400To700, 1.5e-3);
}

TEST_CASE("ASTM E308 weights: the 1 nm sum of the Lagrange-interpolated data, white Y = 100, bandpass correction exact for constants") {
  const Observer& o = Observer::cie1931();
  const SampledSpectrum d50 = illuminant_by_name("D50");
  const MeasuredIntervalWeights w = astm_e308_weights(o, d50, 380, 730, 10);
  CHECK(w.white.y() == Approx(100).epsilon(1e-12));
  // A quadratic reflectance is reproduced exactly by the interpolation (cubic inside, quadratic at
  // the ends), so the weights give its 1 nm CIE sum over 360-830 nm with its end values held.
  std::vector<double> r;
  auto quadratic = [](double l) { return 0.2 + 0.5 * (l - 380) / 350 - 0.3 * std::pow((l - 380) / 350, 2); };
  for (double l : w.wavelengths) r.push_back(quadratic(l));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), white = Eigen::Vector3d::Zero();
  for (int l = 360; l <= 830; ++l) {
    const double s = d50.at(l, Extrapolation::Zero), rho = quadratic(std::clamp(l, 380, 730));
    const Eigen::Vector3d cmf(o.xbar.at(l, Extrapolation::Zero), o.ybar.at(l, Extrapolation::Zero), o.zbar.at(l, Extrapolation::Zero));
    sum += s * rho * cmf, white += s * cmf;
  }
  sum *= 100 / white.y();
  const Eigen::Vector3d got = w.xyz(r);
  // Inside 380-730 the interpolation is exact; the held ends differ from the quadratic only where
  // the end intervals' quadratic meets the held value, a few 1e-4 of Y at most.
  for (int k = 0; k < 3; ++k) CHECK(got[k] == Approx(sum[k]).margin(2e-3));
  // Bandpass correction leaves a constant reflectance's XYZ unchanged (each row of the correction sums to 1).
  const MeasuredIntervalWeights b = astm_e308_weights(o, d50, 380, 730, 10, true);
  const std::vector<double> grey(b.wavelengths.size(), 0.4);
  for (int k = 0; k < 3; ++k) CHECK(b.xyz(grey)[k] == Approx(w.xyz(grey)[k]).epsilon(1e-12));
  double changed = 0;
  for (std::size_t i = 0; i < b.x.size(); ++i) changed = std::max(changed, std::abs(b.x[i] - w.x[i]));
  CHECK(changed > 0.02);
  // Off E308's grid, or too coarse: refused.
  CHECK_THROWS_AS(astm_e308_weights(o, d50, 385, 725, 10), InputError);
}
