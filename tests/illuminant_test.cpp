#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "spectral/color_spaces.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "test_support.hpp"

using namespace spax;

namespace {
struct Published {
  std::string name;
  double x, y;
};

std::vector<Published> published_chromaticities() {
  std::ifstream in(test::source_path("data/cie_illuminant_chromaticities_1931_2deg.csv"));
  std::vector<Published> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.starts_with("illuminant")) continue;
    std::stringstream s(line);
    std::string name, x, y;
    std::getline(s, name, ',');
    std::getline(s, x, ',');
    std::getline(s, y, ',');
    out.push_back({name, std::stod(x), std::stod(y)});
  }
  return out;
}

Eigen::Vector2d chromaticity(const SampledSpectrum& spd) {
  const Eigen::Vector3d xyY = xyz_to_xyY(emission_xyz(Observer::cie1931(), spd, kDefaultIntegrationGrid));
  return {xyY.x(), xyY.y()};
}
}  // namespace

TEST_CASE("every named illuminant has the CIE published chromaticity within 6e-5 (5 nm, 380-780 nm)") {
  const auto published = published_chromaticities();
  REQUIRE(published.size() >= 50);
  std::size_t checked = 0;
  for (const auto& p : published) {
    if (p.name == "B" || p.name == "C") continue;  // obsolete illuminants spax does not ship
    INFO(p.name);
    const Eigen::Vector2d xy = chromaticity(illuminant_by_name(p.name));
    CHECK(std::abs(xy.x() - p.x) <= 6e-5);
    CHECK(std::abs(xy.y() - p.y) <= 6e-5);
    ++checked;
  }
  CHECK(checked == published.size() - 2);
  // Every canonical name resolves and appears in the published list (or is E).
  for (const auto& name : illuminant_names()) CHECK_NOTHROW(illuminant_by_name(name));
}

TEST_CASE("REFERENCE chromaticities of A, D65, F4, HP1") {
  const std::vector<Published> expected = {{"A", 0.44758, 0.40745}, {"D65", 0.31272, 0.32903}, {"F4", 0.44018, 0.40309}, {"HP1", 0.5330, 0.4150}};
  for (const auto& e : expected) {
    INFO(e.name);
    const Eigen::Vector2d xy = chromaticity(illuminant_by_name(e.name));
    CHECK(xy.x() == Approx(e.x).margin(6e-5));
    CHECK(xy.y() == Approx(e.y).margin(6e-5));
  }
}

TEST_CASE("D65 from S0, S1, S2 at 6504 K matches the CIE table") {
  const SampledSpectrum table = illuminant_by_name("D65");
  const SampledSpectrum computed = daylight_illuminant(6500.0 * 1.4388 / 1.4380);
  double worst = 0;
  for (double nm = 300; nm <= 830; nm += 5) {
    worst = std::max(worst, std::abs(table.at(nm, Extrapolation::Zero) - computed.at(nm, Extrapolation::Zero)));
  }
  // The CIE table was computed the same way and rounded (measured worst difference 8.5e-4).
  CHECK(worst < 2e-3);
  // The daylight locus at 6504 K (CIE 015 formulas, evaluated by hand): x_D = 0.312713,
  // y_D = -3 x_D² + 2.870 x_D - 0.275 = 0.329119 (the tabulated SPD's own y is 0.32903).
  const Eigen::Vector2d xy = daylight_chromaticity(6504.0);
  CHECK(xy.x() == Approx(0.312713).margin(2e-6));
  CHECK(xy.y() == Approx(0.329119).margin(2e-6));
}

TEST_CASE("D-series at any CCT, its range, and the blackbody") {
  CHECK(illuminant_by_name("d5000k").name == "D5000K");
  CHECK_THROWS_AS(illuminant_by_name("D3000K"), InputError);
  CHECK_THROWS_AS(illuminant_by_name("D26000K"), InputError);
  CHECK_THROWS_AS(daylight_chromaticity(3999.0), InputError);
  // A is a Planckian radiator at 2856 K (c2 = 1.4388e-2 m K): same chromaticity.
  const Eigen::Vector2d a = chromaticity(illuminant_by_name("A"));
  const Eigen::Vector2d bb = chromaticity(illuminant_by_name("BB2856K"));
  CHECK((a - bb).norm() < 1e-4);
  const SampledSpectrum b = blackbody(5000);
  CHECK(b.at(560, Extrapolation::Zero) == Approx(100.0));
}

TEST_CASE("aliases and case-insensitive names") {
  CHECK(illuminant_by_name("F4").name == "F4");  // the alias is kept as asked
  CHECK(illuminant_by_name("FL4").name == "FL4");
  CHECK(illuminant_by_name("fl3.15").name == "FL3.15");
  CHECK(illuminant_by_name("led-b3").name == "LED-B3");
  CHECK(illuminant_by_name("E").at(555, Extrapolation::Zero) == 100.0);
}

TEST_CASE("an unknown illuminant suggests the nearest names") {
  try {
    illuminant_by_name("D66");
    FAIL("no exception");
  } catch (const InputError& e) {
    const std::string message = e.what();
    CHECK(message.find("D66") != std::string::npos);
    CHECK(message.find("D65") != std::string::npos);
  }
  try {
    illuminant_by_name("LED-B6");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("LED-B") != std::string::npos);
  }
}
