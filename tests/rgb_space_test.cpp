#include <catch2/catch.hpp>

#include "spectral/error.hpp"
#include "spectral/rgb_space.hpp"

using namespace spax;

namespace {
double max_difference(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).cwiseAbs().maxCoeff(); }
}  // namespace

TEST_CASE("RGB → XYZ matrices match the published ones") {
  Eigen::Matrix3d m;
  // IEC 61966-2-1:1999 (4 decimals).
  m << 0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505;
  CHECK(max_difference(RgbSpace::by_name("srgb").to_xyz, m) < 1e-4);
  // Academy S-2014-004 (ACEScg, AP1) and SMPTE ST 2065-1 (AP0), 10 decimals.
  m << 0.6624541811, 0.1340042065, 0.1561876870, 0.2722287168, 0.6740817658, 0.0536895174, -0.0055746495, 0.0040607335,
      1.0103391003;
  CHECK(max_difference(RgbSpace::by_name("acescg").to_xyz, m) < 1e-9);
  m << 0.9525523959, 0.0, 0.0000936786, 0.3439664498, 0.7281660966, -0.0721325464, 0.0, 0.0, 1.0088251844;
  CHECK(max_difference(RgbSpace::by_name("aces2065-1").to_xyz, m) < 1e-9);
  // ITU-R BT.2020 luminance coefficients.
  const Eigen::Matrix3d rec2020 = RgbSpace::by_name("rec2020").to_xyz;
  CHECK(rec2020(1, 0) == Approx(0.2627).margin(5e-5));
  CHECK(rec2020(1, 1) == Approx(0.6780).margin(5e-5));
  CHECK(rec2020(1, 2) == Approx(0.0593).margin(5e-5));
  // Display P3 (Apple; SMPTE EG 432-1 with D65).
  m << 0.4865709, 0.2656677, 0.1982173, 0.2289746, 0.6917385, 0.0792869, 0.0, 0.0451134, 1.0439444;
  CHECK(max_difference(RgbSpace::by_name("display-p3").to_xyz, m) < 1e-6);
  // Sharp RGB: XYZ → sharp is Ward & Eydelberg-Vileshin's M_sharp to the 4 decimals it was given with.
  m << 1.2694, -0.0988, -0.1706, -0.8364, 1.8006, 0.0357, 0.0297, -0.0315, 1.0018;
  CHECK(max_difference(RgbSpace::by_name("sharp").from_xyz, m) < 2e-4);
}

TEST_CASE("white maps to (1,1,1) and transfer functions invert") {
  for (const std::string& name : RgbSpace::names()) {
    INFO(name);
    const RgbSpace& s = RgbSpace::by_name(name);
    const Eigen::Vector3d w(s.white.x() / s.white.y(), 1.0, (1 - s.white.x() - s.white.y()) / s.white.y());
    CHECK((s.from_xyz * w - Eigen::Vector3d::Ones()).norm() < 1e-12);
    for (double v : {0.0, 1e-4, 0.003, 0.02, 0.18, 0.5, 1.0}) CHECK(s.decode(s.encode(v)) == Approx(v).margin(1e-14));
  }
  const RgbSpace& srgb = RgbSpace::by_name("sRGB");
  CHECK(srgb.encode(0.18) == Approx(0.4613561295).epsilon(1e-9));
  CHECK(srgb.encode(1.0) == Approx(1.0));
  CHECK(RgbSpace::by_name("rec2020").encode(0.018053968510807) == Approx(4.5 * 0.018053968510807));
  CHECK_THROWS_AS(RgbSpace::by_name("adobe"), InputError);
}
