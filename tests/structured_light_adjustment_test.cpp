// A device and turntable without markers, from the object itself: the projector's grid found
// sub-pixel in a decoded view (against the closed-form inverse of a known affine map), the
// support's height in a cloud, and a turntable's axis and angles recovered by ICP over the steps
// of a shape with no symmetry.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <set>

#include <Eigen/LU>

#include "fit/calibration/structured_light_adjustment.hpp"
#include "fit/calibration/turntable_alignment.hpp"
#include "fit/geometry/support_plane.hpp"
#include "render/device/capture_geometry.hpp"

using namespace spax;

TEST_CASE("the projector's grid is found to a fraction of a pixel where a view decoded an affine map") {
  // Camera pixel centre u ↦ projector coordinate p = A u + b; each pixel decodes floor(p).
  const std::uint32_t width = 64, height = 48;
  Eigen::Matrix2d a;
  a << 7.3, 1.1, -0.8, 6.2;
  const Eigen::Vector2d b(12.4, 30.7);
  DecodedView d;
  d.column.resize(width * height), d.row.resize(width * height), d.state.assign(width * height, kDecoded);
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 0; x < width; ++x) {
      const Eigen::Vector2d p = a * Eigen::Vector2d(x + 0.5, y + 0.5) + b;
      d.column[y * width + x] = static_cast<std::int32_t>(std::floor(p.x())), d.row[y * width + x] = static_cast<std::int32_t>(std::floor(p.y()));
    }
  const std::uint32_t stride = 8, columns = 64, rows = 48;
  const auto found = projector_grid_in_view(d, width, height, stride, columns, rows, 1.0);
  std::set<std::uint32_t> seen;
  double worst = 0, sum = 0;
  for (const auto& [g, pixel] : found) {
    CHECK(seen.insert(g).second);  // each grid point once
    const Eigen::Vector2d q((g % columns + 0.5) * stride, (g / columns + 0.5) * stride);
    const double e = (pixel - a.inverse() * (q - b)).norm();
    worst = std::max(worst, e), sum += e * e;
  }
  // A codeword's ±½ projector pixel (σ 0.29) is about 1/7 of a camera pixel here; nine of them
  // fit the map, so the position's σ is some 0.015 camera pixel.
  CHECK(std::sqrt(sum / static_cast<double>(found.size())) < 0.03);
  CHECK(worst < 0.1);
  // Every grid point whose camera position lies a pixel and a half inside the image is found.
  std::size_t inside = 0;
  for (std::uint32_t r = 0; r < rows; ++r)
    for (std::uint32_t c = 0; c < columns; ++c) {
      const Eigen::Vector2d u = a.inverse() * (Eigen::Vector2d((c + 0.5) * stride, (r + 0.5) * stride) - b);
      inside += u.x() > 1.5 && u.y() > 1.5 && u.x() < width - 1.5 && u.y() < height - 1.5;
    }
  CHECK(inside > 100);
  CHECK(found.size() >= inside);
  // An edge (codewords jumping across a column) finds nothing there.
  for (std::uint32_t y = 0; y < height; ++y)
    for (std::uint32_t x = 32; x < width; ++x) d.column[y * width + x] += 40;
  for (const auto& [g, pixel] : projector_grid_in_view(d, width, height, stride, columns, rows, 1.0)) CHECK(std::abs(pixel.x() - 32) > 1);
}

TEST_CASE("the support is the plane through the densest layer near the holder plane") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<SurfacePoint> points;
  // A turntable's top 0.4 mm up and tilted by 0.3° about y, its points spread evenly over a
  // projector stripe's depth (±0.8 mm), and an object's wall rising above it.
  const double slope = std::tan(0.3 * M_PI / 180);
  for (int i = 0; i < 20000; ++i) {
    const double x = 60 * u(rng), y = 60 * u(rng);
    points.push_back({Eigen::Vector3d(x, y, 0.4 + slope * x + 0.8 * u(rng)), 0, 0});
  }
  for (int i = 0; i < 20000; ++i) points.push_back({Eigen::Vector3d(20, 0, 0.4 + 40 * (u(rng) + 1)), 0, 0});
  const SupportPlane top = find_support_plane(points);
  CHECK(top.height == Approx(0.4).margin(0.03));
  CHECK(top.slope_x == Approx(slope).margin(0.0005));
  CHECK(top.slope_y == Approx(0).margin(0.0005));
  CHECK(top.points > 15000);
  CHECK(find_support_plane({}).points == 0);
}

TEST_CASE("a turntable's axis and angles come back from the steps' clouds of a shape without symmetry") {
  // The truth: axis tilted 0.6° and crossing 1.5 mm off the origin, steps every 90° (the last 0.3° off).
  Capture truth;
  truth.turntable_deg = {0, 90, 180.3, 270};
  truth.turntable_axis.direction = Eigen::Vector3d(std::tan(0.6 * M_PI / 180), 0.3 * std::tan(0.6 * M_PI / 180), 1).normalized();
  truth.turntable_axis.point = Eigen::Vector3d(1.5, -0.7, 0);
  Capture nominal = truth;
  nominal.turntable_deg = {0, 90, 180, 270};
  nominal.turntable_axis = {};
  // An ellipsoid off the axis with a bump (no symmetry), seen whole at every step; its points in
  // the truth's device frame at each step, then in the nominal's holder frame, as triangulation
  // with the nominal turntable gives them.
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  std::vector<SurfacePoint> points;
  std::vector<std::uint32_t> step_of_view = {0, 1, 2, 3};
  std::vector<Eigen::Vector3d> eyes;
  for (std::uint32_t s = 0; s < 4; ++s) {
    eyes.push_back(Eigen::Vector3d(0, -400, 200));
    for (int i = 0; i < 6000; ++i) {
      Eigen::Vector3d d(n(rng), n(rng), n(rng));
      d.normalize();
      Eigen::Vector3d x(8 + 25 * d.x(), 15 * d.y(), 30 + 20 * d.z());
      x.z() += 6 * std::exp(-((d - Eigen::Vector3d(0.6, 0.6, 0.5).normalized()).squaredNorm()) / 0.05);
      const Eigen::Vector3d device = step_frame(truth, s).device_point(x);
      points.push_back({step_frame(nominal, s).point(device), 0, static_cast<std::uint16_t>(s)});
    }
  }
  const TurntableAlignment t = align_turntable(nominal, points, step_of_view, eyes);
  REQUIRE_FALSE(t.kept_nominal);
  CHECK(t.misfit_mm < 0.1 * t.misfit_nominal_mm);
  Capture aligned = nominal;
  aligned.turntable_axis = t.axis, aligned.turntable_deg = t.angles_deg;
  CHECK(std::acos(aligned.turntable_axis.direction.dot(truth.turntable_axis.direction)) * 180 / M_PI < 0.05);
  CHECK((aligned.turntable_axis.point - truth.turntable_axis.point).norm() < 0.1);
  CHECK(aligned.turntable_deg[2] == Approx(180.3).margin(0.03));
}
