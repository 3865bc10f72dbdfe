#include <catch2/catch.hpp>

#include <random>

#include "spectral/color_spaces.hpp"

using namespace spax;

TEST_CASE("XYZ ↔ L*a*b*, L*u*v*, xyY, LCh round trips") {
  const Eigen::Vector3d white(95.047, 100.0, 108.883);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.2);
  for (int i = 0; i < 1000; ++i) {
    // Include very dark colours to cover the linear segment below the knee.
    const double scale = i % 3 == 0 ? 0.005 : 100.0;
    const Eigen::Vector3d xyz(u(rng) * scale, u(rng) * scale + 1e-6, u(rng) * scale);
    CHECK((lab_to_xyz(xyz_to_lab(xyz, white), white) - xyz).norm() < 1e-10 * (1 + xyz.norm()));
    CHECK((luv_to_xyz(xyz_to_luv(xyz, white), white) - xyz).norm() < 1e-10 * (1 + xyz.norm()));
    CHECK((xyY_to_xyz(xyz_to_xyY(xyz)) - xyz).norm() < 1e-12 * (1 + xyz.norm()));
    const Eigen::Vector3d lab = xyz_to_lab(xyz, white);
    CHECK((lch_to_lab(lab_to_lch(lab)) - lab).norm() < 1e-10);
  }
}

TEST_CASE("L*a*b* of known points") {
  const Eigen::Vector3d white(96.422, 100.0, 82.521);
  CHECK((xyz_to_lab(white, white) - Eigen::Vector3d(100, 0, 0)).norm() < 1e-12);
  // Y/Yn = 0.18 → L* = 49.496 (the mid-grey of photography).
  CHECK(xyz_to_lab(0.18 * white, white).x() == Approx(49.4961).margin(1e-4));
  // Below the knee L* = κ Y/Yn.
  CHECK(xyz_to_lab(0.001 * white, white).x() == Approx(24389.0 / 27.0 * 0.001));
  // The knee is continuous.
  const double knee = 216.0 / 24389.0;
  CHECK(xyz_to_lab((knee * (1 - 1e-12)) * white, white).x() == Approx(xyz_to_lab((knee * (1 + 1e-12)) * white, white).x()));
  const Eigen::Vector3d lch = lab_to_lch({50, 0, -20});
  CHECK(lch.y() == Approx(20));
  CHECK(lch.z() == Approx(270));
}

TEST_CASE("CIE 1960 UCS of the equal-energy white") {
  const Eigen::Vector2d uv = xyz_to_uv1960({1, 1, 1});
  CHECK(uv.x() == Approx(4.0 / 19.0));
  CHECK(uv.y() == Approx(6.0 / 19.0));
}
