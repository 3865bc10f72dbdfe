#include <catch2/catch.hpp>

#include "render/material/builtin_materials.hpp"
#include "render/device/gray_code.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "spectral/illuminant.hpp"

using namespace spax;

namespace {
// One camera looking straight down from 500 mm, one white LED straight above at 400 mm.
Capture overhead_rig() {
  Capture c;
  c.device = "test";
  CaptureCamera cam;
  cam.id = "cam";
  cam.width = 41, cam.height = 31, cam.focal_px = 800, cam.cx = 20.5, cam.cy = 15.5;
  cam.pose.rotation << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // x right, y down (−y world), z forward (down)
  cam.pose.translation = Eigen::Vector3d(0, 0, 500);
  cam.qe = {"qe", {380, 780}, {0.6, 0.6}};
  c.cameras.push_back(cam);
  c.turntable_deg = {0};
  c.lights.push_back({"w", "white", Eigen::Vector3d(0, 0, 400), illuminant_by_name("LED-B3"), 1.0});
  c.frames.push_back({"f.tif", 0, "cam", "w", "", 0, 0.004, -1});
  return c;
}
}  // namespace

TEST_CASE("a frame of a flat Lambertian sample matches closed-form radiometry") {
  const SpectralTable grey{{380, 780}, {"grey"}, {{0.5, 0.5}}};
  const Material chart = builtin_material("chart", {0, 1, &grey});  // 16 mm square, flat
  const Capture rig = overhead_rig();
  SimulationOptions options;
  const std::vector<double> e = frame_electrons(chart, rig, rig.frames[0], options);
  const CaptureCamera& cam = rig.cameras[0];
  std::size_t checked = 0;
  for (std::uint32_t py = 0; py < cam.height; ++py)
    for (std::uint32_t px = 0; px < cam.width; ++px) {
      // The pixel's ray meets the plane z = 0 at (x, y); the chart covers |x|, |y| ≤ 7.5 mm.
      const double x = (px + 0.5 - cam.cx) / cam.focal_px * 500, y = -(py + 0.5 - cam.cy) / cam.focal_px * 500;
      if (std::abs(x) > 7.4 || std::abs(y) > 7.4) continue;
      const double r2 = x * x + y * y + 400.0 * 400.0, cos_i = 400.0 / std::sqrt(r2);
      // E = I cosθ / r² relative to 1/400², times ρ, times the white-diffuser reference electrons.
      const double expected = options.white_electrons * 0.5 * cos_i * (400.0 * 400.0 / r2);
      INFO("pixel " << px << "," << py);
      CHECK(e[py * cam.width + px] == Approx(expected).epsilon(1e-9));
      ++checked;
    }
  CHECK(checked > 100);

  // With vignetting every pixel loses exactly cos⁴ of its angle off the optical axis.
  Capture vignetted = rig;
  vignetted.cameras[0].vignetting = 1.0;
  const std::vector<double> v = frame_electrons(chart, vignetted, vignetted.frames[0], options);
  for (std::uint32_t py = 0; py < cam.height; ++py)
    for (std::uint32_t px = 0; px < cam.width; ++px) {
      const double x = (px + 0.5 - cam.cx) / cam.focal_px, y = (py + 0.5 - cam.cy) / cam.focal_px;
      const double cos4 = std::pow(1.0 / (1.0 + x * x + y * y), 2);
      CHECK(v[py * cam.width + px] == Approx(cos4 * e[py * cam.width + px]).epsilon(1e-12));
    }
}

TEST_CASE("simulated frames: deterministic, noise on and off, saturation") {
  const Material tile = builtin_material("tile", {32, 1, nullptr});
  Tac7Options o;
  o.resolution = 16, o.turntable_steps = 1, o.white_leds = 3, o.filtered_leds = 1, o.filters = 2;
  o.projector_width = 64, o.projector_height = 32;
  const Capture plan = tac7_capture_plan(o);
  SimulationOptions a;
  const auto f1 = simulate_frames(tile, plan, a), f2 = simulate_frames(tile, plan, a);
  CHECK(f1 == f2);
  SimulationOptions other = a;
  other.seed = 2;
  CHECK(simulate_frames(tile, plan, other) != f1);
  SimulationOptions quiet = a;
  quiet.noise = false;
  const auto clean = simulate_frames(tile, plan, quiet);
  for (std::size_t f = 0; f < clean.size(); ++f)
    for (std::uint16_t v : clean[f]) {
      REQUIRE(v >= 64);    // never below the black level without noise
      REQUIRE(v <= 4095);  // nor beyond the ADC
    }
}

TEST_CASE("projector patterns on a plane decode to the columns the projector geometry predicts") {
  const SpectralTable grey{{380, 780}, {"grey"}, {{0.6, 0.6}}};
  const Material chart = builtin_material("chart", {0, 1, &grey});  // flat, 15 mm across
  Capture rig = overhead_rig();
  CaptureProjector p;
  p.width = 64, p.height = 32, p.focal_px = 400, p.cx = 32, p.cy = 16, p.black_level = 0.02;
  // The projector 300 mm up and 200 mm to the side, aimed at the centre.
  const Eigen::Vector3d eye(200, 0, 300), forward = (-eye).normalized();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  p.pose.rotation.col(0) = right, p.pose.rotation.col(1) = forward.cross(right), p.pose.rotation.col(2) = forward;
  p.pose.translation = eye;
  rig.projector = p;
  const GrayCodePatterns patterns(p.width, p.height);
  std::vector<std::vector<double>> frames;
  for (std::size_t i = 0; i < patterns.count(); ++i) {
    const CaptureFrame f{"f.tif", static_cast<std::uint32_t>(i), "cam", "", "", 0, 0.02, static_cast<int>(i)};
    frames.push_back(frame_electrons(chart, rig, f, SimulationOptions{}));
  }
  const CaptureCamera& cam = rig.cameras[0];
  std::size_t decoded = 0, agree = 0;
  for (std::uint32_t py = 0; py < cam.height; ++py)
    for (std::uint32_t px = 0; px < cam.width; ++px) {
      const std::size_t i = py * cam.width + px;
      if (frames[0][i] <= 0) continue;  // not lit by the projector's white frame
      std::uint32_t gray = 0;
      for (int b = 0; b < patterns.column_bits(); ++b) gray = (gray << 1) | (frames[2 + 2 * b][i] > frames[3 + 2 * b][i] ? 1 : 0);
      const std::uint32_t column = gray_decode(gray);
      // Where this pixel's ray meets the plane, and which projector column lights that point.
      const double x = (px + 0.5 - cam.cx) / cam.focal_px * 500, y = -(py + 0.5 - cam.cy) / cam.focal_px * 500;
      const Eigen::Vector3d local = p.pose.rotation.transpose() * (Eigen::Vector3d(x, y, 0) - p.pose.translation);
      const double u = p.focal_px * local.x() / local.z() + p.cx;
      ++decoded;
      if (static_cast<double>(column) == std::floor(u)) ++agree;
    }
  INFO(agree << " of " << decoded << " pixels decode to the predicted column");
  CHECK(decoded > 200);
  // Each pixel samples one point (its centre ray), so every decoded column is exact.
  CHECK(agree == decoded);
}
