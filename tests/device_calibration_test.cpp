// The device's geometry as calibration sees it: the turntable about a tilted, offset axis, the
// holder's markers (corners against OpenCV's bitmaps, layout checks, their manifest round trip),
// the tolerance perturbation's bounds, and marker detection on a rendered view against the
// corners projected through the true device.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "fit/calibration/marker_detection.hpp"
#include "formats/capture/capture_manifest.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/device/device_tolerance.hpp"
#include "render/device/holder_markers.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "spectral/error.hpp"

using namespace spax;
using Catch::Matchers::WithinAbs;

TEST_CASE("a step frame turns about the turntable's axis: the axis stays, the nominal axis is to_turned_frame") {
  const Eigen::Vector3d v(12, -40, 7);
  const StepFrame nominal = step_frame(0.7);
  CHECK((nominal.point(v) - to_turned_frame(v, 0.7)).norm() < 1e-12);
  TurntableAxis axis;
  axis.direction = Eigen::Vector3d(0.02, -0.01, 1).normalized();
  axis.point = Eigen::Vector3d(1.5, -0.7, 0);
  const StepFrame f = step_frame(1.1, axis);
  for (double t : {-30.0, 0.0, 55.0}) CHECK((f.point(axis.point + t * axis.direction) - (axis.point + t * axis.direction)).norm() < 1e-12);
  CHECK((f.device_point(f.point(v)) - v).norm() < 1e-12);
  // The holder turns by +θ about the axis as seen from the device: device = R(a, θ)(x − p) + p.
  const Eigen::Vector3d holder(30, 10, 0);
  CHECK((f.device_point(holder) - (Eigen::AngleAxisd(1.1, axis.direction) * (holder - axis.point) + axis.point)).norm() < 1e-12);
}

TEST_CASE("marker corners follow OpenCV's bitmap: columns along +x, rows along −y") {
  const CaptureMarker m{7, 10, 20, 24};
  const auto c = marker_corners(m);
  CHECK((c[0] - Eigen::Vector3d(-2, 32, 0)).norm() < 1e-12);  // the bitmap's top left
  CHECK((c[2] - Eigen::Vector3d(22, 8, 0)).norm() < 1e-12);   // bottom right
  Capture cap;
  cap.marker_dictionary = "DICT_4X4_50";
  cap.markers = {m};
  const HolderPrint print(cap);
  const MarkerBitmap b = marker_bitmap("DICT_4X4_50", 7);
  REQUIRE(b.cells == 6);
  for (int r = 0; r < 6; ++r)
    for (int col = 0; col < 6; ++col) {  // each cell's centre reads the bitmap's cell
      const double x = -2 + (col + 0.5) * 4, y = 32 - (r + 0.5) * 4;
      CHECK(*print.reflectance(x, y) == (b.white[std::size_t(r) * 6 + col] ? kMarkerWhite : kHolderReflectance));
    }
  CHECK(*print.reflectance(10 + 13, 20) == kMarkerWhite);  // the quiet zone, a cell wide
  CHECK_FALSE(print.reflectance(10 + 16.5, 20));
  CHECK_THROWS_AS(marker_bitmap("DICT_4X4_50", 50), InputError);
  CHECK_THROWS_AS(marker_bitmap("DICT_4X4_5", 0), InputError);
}

TEST_CASE("builtin:tac7's markers clear the standards and leave the sample 0.6 of the holder; the manifest keeps them and the axis") {
  Tac7Options o;
  o.markers = true, o.holder_mm = 200, o.resolution = 16;
  Capture c = tac7_capture_plan(o);
  CHECK(c.markers.size() == 12);
  CHECK(marker_layout_problems(c).empty());
  CHECK_THAT(sample_square_mm(c), WithinAbs(120, 1e-9));
  c.turntable_axis.direction = Eigen::Vector3d(0.01, 0, 1).normalized();
  c.turntable_axis.point = Eigen::Vector3d(0.5, -0.25, 0);
  const Capture back = parse_capture_manifest(capture_manifest_xml(c), "m.xml");
  CHECK(capture_manifest_xml(back) == capture_manifest_xml(c));
  CHECK((back.turntable_axis.direction - c.turntable_axis.direction).norm() < 1e-15);
  REQUIRE(back.markers.size() == 12);
  CHECK(back.markers[5].x_mm == c.markers[5].x_mm);
  c.markers[1] = c.markers[0];
  c.markers[1].x_mm += 5;
  const auto problems = marker_layout_problems(c);
  REQUIRE(problems.size() == 2);
  CHECK(problems[0] == "marker 0 appears twice");
  CHECK(problems[1] == "marker 0 overlaps marker 0");
}

TEST_CASE("a device built to tolerance stays within it") {
  Tac7Options o;
  o.resolution = 100, o.turntable_steps = 4;
  const Capture nominal = tac7_capture_plan(o);
  DeviceTolerance t;
  t.position_mm = 2, t.rotation_deg = 1, t.intrinsics = 0.01;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Capture real = perturbed_device(nominal, t, seed);
    double moved = 0;
    for (std::size_t k = 0; k < nominal.cameras.size(); ++k) {
      const CaptureCamera &a = nominal.cameras[k], &b = real.cameras[k];
      moved = std::max(moved, (a.pose.translation - b.pose.translation).norm());
      CHECK((a.pose.translation - b.pose.translation).norm() <= 2 + 1e-12);
      CHECK(Eigen::AngleAxisd(a.pose.rotation.transpose() * b.pose.rotation).angle() <= 1 * M_PI / 180 + 1e-12);
      CHECK(std::abs(b.focal_px / a.focal_px - 1) <= 0.01);
      CHECK(std::abs(b.cx - a.cx) <= 1.0);
    }
    CHECK(moved > 0.1);
    CHECK(real.turntable_deg[0] == 0);
    for (std::size_t s = 1; s < 4; ++s) CHECK(std::abs(real.turntable_deg[s] - nominal.turntable_deg[s]) <= 0.1);
    CHECK(std::acos(real.turntable_axis.direction.z()) <= 1 * M_PI / 180 + 1e-12);
    CHECK(real.turntable_axis.point.norm() <= 2 + 1e-12);
    CHECK(real.lights.front().position == nominal.lights.front().position);
  }
  CHECK(perturbed_device(nominal, t, 5).cameras[2].pose.translation == perturbed_device(nominal, t, 5).cameras[2].pose.translation);
  CHECK_THROWS_AS(parse_device_tolerance("2"), InputError);
  CHECK_THROWS_AS(parse_device_tolerance("2,-1"), InputError);
  CHECK(parse_device_tolerance("2,1,0.005").intrinsics == 0.005);
}

TEST_CASE("markers found in a rendered view sit where the true device projects their corners") {
  Tac7Options o;
  o.markers = true, o.holder_mm = 200, o.resolution = 160, o.turntable_steps = 2, o.white_leds = 8, o.filtered_leds = 0, o.projector = false, o.dark_frames = false;
  const Capture nominal = tac7_capture_plan(o);
  DeviceTolerance t;
  t.position_mm = 2, t.rotation_deg = 1;
  const Capture real = perturbed_device(nominal, t, 9);
  BuiltinOptions b;
  b.resolution = 64;
  const Material tile = builtin_material("tile", b);
  SimulationOptions so;
  so.noise = false;
  const auto frames = simulate_frames(tile, real, so);
  std::vector<int> ids;
  for (const CaptureMarker& m : real.markers) ids.push_back(m.id);
  for (const std::string camera : {"cam0", "cam2"}) {
    const CaptureCamera& cam = capture_item(real.cameras, camera, "camera");
    const std::vector<float> image = marker_image(real, [&](std::size_t i) { return frames[i]; }, camera, 1);
    const auto found = detect_markers(image, cam.width, cam.height, real.marker_dictionary, ids);
    CHECK(found.size() >= 10);
    double sum = 0;
    for (const DetectedMarker& d : found) {
      const auto corners = marker_corners(real.markers[static_cast<std::size_t>(d.id)]);
      for (int j = 0; j < 4; ++j) sum += (d.corners[j] - *project_to_camera(cam, corners[j], step_frame(real, 1))).squaredNorm();
    }
    const double rms = std::sqrt(sum / (8.0 * static_cast<double>(found.size())));
    INFO(camera << " corner RMS " << rms << " px");
    CHECK(rms < 0.25);  // 3 px cells at 160²; 0.02 px at 256² (tests/cli/self_calibrate.sh's capture)
  }
}
