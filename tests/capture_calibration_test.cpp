#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "fit/frames/capture_calibration.hpp"
#include "render/material/builtin_materials.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/device/tac7.hpp"
#include "render/device/virtual_scanner.hpp"
#include "spectral/error.hpp"
#include "spectral/camera/hdr_merge.hpp"

using namespace spax;

namespace {

struct Simulated {
  Capture capture;
  std::vector<std::vector<std::uint16_t>> frames;
};

Simulated simulate(Tac7Options o, const std::function<void(Capture&)>& change_truth = {}) {
  Simulated s;
  s.capture = tac7_capture_plan(o);
  Capture truth = s.capture;
  if (change_truth) change_truth(truth);
  const Material tile = builtin_material("tile", {96, 1, nullptr});
  s.frames = simulate_frames(tile, truth, {});
  return s;
}

Tac7Options small_plan() {
  Tac7Options o;
  o.resolution = 128, o.turntable_steps = 1, o.exposures = 3, o.white_leds = 4, o.filtered_leds = 1, o.filters = 10, o.projector = false;
  return o;
}

// The holder (5 % black aluminium) seen by a calibrated frame should read 0.05 cos θi (400/d)².
double holder_ratio(const Capture& c, const CalibratedFrame& f) {
  const CaptureCamera* cam = nullptr;
  for (const auto& k : c.cameras)
    if (k.id == f.camera) cam = &k;
  Eigen::Vector3d light = Eigen::Vector3d::Zero();
  for (const auto& l : c.lights)
    if (l.id == f.light) light = to_turned_frame(l.position, c.turntable_deg[f.step] * M_PI / 180);
  double sum = 0, weight = 0;
  for (std::uint32_t y = 0; y < f.height; ++y)
    for (std::uint32_t x = 0; x < f.width; ++x) {
      Eigen::Vector3d q;
      if (!hit_holder_plane(camera_ray(*cam, x + 0.5, y + 0.5, c.turntable_deg[f.step] * M_PI / 180), q)) continue;
      // Well clear of the tile (±60 mm, plus its relief's shadows) and of the standards.
      if (std::max(std::abs(q.x()), std::abs(q.y())) < 62 || std::max(std::abs(q.x()), std::abs(q.y())) > 68) continue;
      if (std::min(std::abs(std::abs(q.x()) - 65), std::abs(std::abs(q.y()) - 65)) < 7 && std::abs(q.x()) > 55 && std::abs(q.y()) > 55) continue;
      const std::size_t p = std::size_t(y) * f.width + x;
      if (f.flags[p]) continue;
      const Eigen::Vector3d to = light - q;
      const double d = to.norm(), expected = 0.05 * to.z() / d * (400 / d) * (400 / d);
      sum += f.value[p] / f.variance[p] * expected, weight += expected * expected / f.variance[p];
    }
  return sum / weight;  // weighted least-squares ratio measured / expected
}

}  // namespace

TEST_CASE("capture calibration: standards within 0.5 %, bands as the device predicts, the holder reads its reflectance") {
  for (bool vignetting : {false, true}) {
    Tac7Options o = small_plan();
    o.vignetting = vignetting;
    const Simulated s = simulate(o);
    const CaptureCalibration cal = calibrate_capture(s.capture, [&](std::size_t i) { return s.frames[i]; });
    REQUIRE(cal.frames.size() == 4u * (4 + 10));  // per camera: 4 white LEDs + 1 LED × 10 filters
    REQUIRE(cal.dark_levels.size() == 4u * 4);    // 4 cameras × (4, 16, 64 ms white brackets, 50 ms filtered)
    for (const auto& d : cal.dark_levels) CHECK(d.mean_dn == Approx(d.model_dn).margin(0.05));
    // Standards: every frame's reading with the scale from the other three, averaged per standard.
    REQUIRE(cal.standards.size() == 4);
    for (const auto& st : cal.standards) {
      INFO("vignetting " << vignetting << ", standard " << st.id << ": relative error " << st.relative_error << " over " << st.frames << " frames");
      CHECK(st.frames >= 30);  // s97 clips in the brightest bands' single 50 ms exposure
      CHECK(std::abs(st.relative_error) < 0.005);
    }
    // Band corrections: the device's SPD × filter × QE predicts what the standards read. Per band,
    // the median over the cameras (cam3 sees 2–3 pixels of a standard; single frames are noisy).
    std::map<std::string, std::vector<double>> by_band;
    for (const CalibratedFrame& f : cal.frames) {
      REQUIRE(f.calibrated);
      by_band[f.filter.empty() ? "white" : f.filter].push_back(f.band_correction);
    }
    for (auto& [band, v] : by_band) {
      std::sort(v.begin(), v.end());
      // f400 is the faint end (the white standard collects ~230 e⁻ there): 2 % is its noise.
      INFO("band " << band << ": median correction " << v[v.size() / 2]);
      CHECK(v[v.size() / 2] == Approx(1).epsilon(band == "f400" ? 0.02 : 0.01));
    }
    for (const CalibratedFrame& f : cal.frames)
      if (f.filter.empty() && f.camera != "cam3") {
        INFO(calibrated_frame_name(f) << ", vignetting " << vignetting);
        CHECK(holder_ratio(s.capture, f) == Approx(1).epsilon(0.01));
      }
  }
}
TEST_CASE("capture calibration: a drifting LED is tracked by the standards in its frames") {
  // The LED w1 flashed at 90 % of what the manifest says: its frames' scale drops by 10 %, the
  // calibrated frames stay right, and the band correction reports the drift.
  Tac7Options o = small_plan();
  o.filtered_leds = 0;
  const Simulated s = simulate(o, [](Capture& truth) { truth.lights[1].intensity = 0.9; });
  const CaptureCalibration cal = calibrate_capture(s.capture, [&](std::size_t i) { return s.frames[i]; });
  for (const CalibratedFrame& f : cal.frames) {
    if (f.camera == "cam3") continue;  // 2–3 pixels per standard: too few for a 1 % statement
    INFO(calibrated_frame_name(f) << ": band correction " << f.band_correction);
    CHECK(f.band_correction == Approx(f.light == "w1" ? 0.9 : 1.0).epsilon(0.01));
    CHECK(holder_ratio(s.capture, f) == Approx(1).epsilon(0.01));
  }
}

TEST_CASE("capture calibration: a camera that sees no standard whole borrows a scale under the same light") {
  Tac7Options o = small_plan();
  o.filtered_leds = 0;
  Capture plan = tac7_capture_plan(o);
  CaptureCamera& steep = plan.cameras[3];  // 67.5° at 16²: a standard is under a pixel across
  const double shrink = 16.0 / steep.width;
  steep.width = steep.height = 16, steep.focal_px *= shrink, steep.cx *= shrink, steep.cy *= shrink;
  const Material tile = builtin_material("tile", {96, 1, nullptr});
  const auto frames = simulate_frames(tile, plan, {});
  const CaptureCalibration cal = calibrate_capture(plan, [&](std::size_t i) { return frames[i]; });
  for (const CalibratedFrame& f : cal.frames) {
    if (f.camera != "cam3") continue;
    CHECK(f.standards.empty());
    CHECK(f.scale_from != "");
    CHECK(f.scale_from != "cam3");
    CHECK(std::isnan(f.band_correction));
    // The same cameras' QE: the borrowed scale is right; the holder reads its reflectance.
    CHECK(holder_ratio(plan, f) == Approx(1).epsilon(0.02));
  }
}

TEST_CASE("capture calibration: gain and read noise left out of the manifest are estimated by photon transfer") {
  Tac7Options o = small_plan();
  o.filtered_leds = 0;
  const Simulated s = simulate(o);
  Capture unknown = s.capture;
  for (CaptureCamera& cam : unknown.cameras) cam.sensor.gain = NAN, cam.sensor.read_noise = NAN;
  const CaptureCalibration cal = calibrate_capture(unknown, [&](std::size_t i) { return s.frames[i]; });
  REQUIRE(cal.noise_estimates.size() == 4);
  for (const auto& e : cal.noise_estimates) {
    INFO(e.camera << ": gain " << e.gain << ", read noise " << e.read_noise << " from " << e.pixels << " pixels");
    CHECK(e.gain == Approx(2.5).epsilon(0.03));
    CHECK(e.read_noise == Approx(2.5).epsilon(0.05));
  }
  for (const auto& st : cal.standards) CHECK(std::abs(st.relative_error) < 0.005);
  Capture no_darks = unknown;
  std::erase_if(no_darks.frames, [](const CaptureFrame& f) { return f.dark; });
  auto by_page = [&](std::size_t i) {  // the frames without dark ones: find each by file and page
    for (std::size_t k = 0; k < s.capture.frames.size(); ++k)
      if (s.capture.frames[k].file == no_darks.frames[i].file && s.capture.frames[k].subimage == no_darks.frames[i].subimage) return s.frames[k];
    return std::vector<std::uint16_t>{};
  };
  CHECK_THROWS_WITH(calibrate_capture(no_darks, by_page), Catch::Matchers::Contains("camera cam0: photon transfer: the gain and read noise are not in the manifest, and there are no dark frames"));
}

TEST_CASE("capture calibration: refused captures name the frames") {
  Tac7Options o = small_plan();
  o.resolution = 48, o.white_leds = 1, o.filtered_leds = 0;
  Simulated s = simulate(o);
  auto reader = [&](std::size_t i) { return s.frames[i]; };
  SECTION("no standard in view") {
    Capture moved = s.capture;
    for (CaptureStandard& st : moved.standards) st.x_mm += 500;  // off the holder
    CHECK_THROWS_WITH(calibrate_capture(moved, reader), Catch::Matchers::Contains("cam0_step0.tif#0 (camera cam0, light w0): no reflectance standard in view"));
  }
  SECTION("two brackets at the same exposure") {
    Capture same = s.capture;
    same.frames[1].exposure_s = same.frames[0].exposure_s;
    CHECK_THROWS_WITH(calibrate_capture(same, reader), Catch::Matchers::Contains("cam0_step0.tif#0 and cam0_step0.tif#1 bracket the same light"));
  }
  SECTION("every exposure clipped") {
    for (std::size_t i = 0; i < 3; ++i) std::fill(s.frames[i].begin(), s.frames[i].end(), std::uint16_t(4095));
    CHECK_THROWS_WITH(calibrate_capture(s.capture, reader), Catch::Matchers::Contains("every pixel of cam0_step0.tif#0 … cam0_step0.tif#2 is clipped"));
  }
}
