#include "render/device/tac7.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "render/device/device_parts.hpp"
#include "render/device/gray_code.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"

namespace spax {
namespace {

constexpr double kDeg = M_PI / 180.0;

}  // namespace

Capture tac7_capture_plan(const Tac7Options& o) {
  if (o.resolution < 8 || o.resolution > 8192) throw InputError("--resolution " + std::to_string(o.resolution) + " must be 8..8192");
  if (o.turntable_steps < 1 || o.turntable_steps > 360) throw InputError("--turntable-steps must be 1..360");
  if (o.exposures < 1 || o.exposures > 8) throw InputError("--exposures must be 1..8");
  if (!(o.shortest_exposure_s >= 1e-6 && o.shortest_exposure_s <= 10)) throw InputError("--shortest-exposure must be 1e-6 .. 10 s");
  if (o.white_leds < 1 || o.white_leds > 1000 || o.filters > 64 || o.filtered_leds > 64)
    throw InputError("builtin:tac7: LED and filter counts out of range");

  Capture c;
  c.device = "builtin:tac7";
  c.holder_mm = o.holder_mm;
  const double camera_distance = 500, light_radius = 400;
  const double half_field = 0.55 * o.holder_mm;  // a little more than the holder, in mm at the centre
  const double focal = 0.5 * o.resolution * camera_distance / half_field;
  const double inclinations[4] = {5, 22.5, 45, 67.5};
  for (int k = 0; k < 4; ++k) {
    CaptureCamera cam = machine_vision_camera("cam" + std::to_string(k), o.resolution, focal, look_at(on_sphere(camera_distance, inclinations[k] * kDeg, 0.0)));
    cam.vignetting = o.vignetting ? 1.0 : 0.0;
    c.cameras.push_back(cam);
  }
  for (std::uint32_t s = 0; s < o.turntable_steps; ++s) c.turntable_deg.push_back(360.0 * s / o.turntable_steps);

  const SampledSpectrum white = illuminant_by_name("LED-B3");  // a phosphor-converted white LED, 4100 K
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::uint32_t k = 0; k < o.white_leds; ++k) {
    // Fibonacci spiral over inclinations 10°..75°: even coverage of the useful hemisphere.
    const double z = std::cos(10 * kDeg) - (std::cos(10 * kDeg) - std::cos(75 * kDeg)) * (k + 0.5) / o.white_leds;
    c.lights.push_back({"w" + std::to_string(k), "white", on_sphere(light_radius, std::acos(z), golden * k), white, 1.0});
  }
  for (std::uint32_t k = 0; k < o.filtered_leds; ++k)
    c.lights.push_back({"c" + std::to_string(k), "colour", on_sphere(light_radius, 45 * kDeg, (45.0 + 90.0 * k) * kDeg), white, 1.0});
  c.filters = filter_wheel(o.filters);
  std::size_t patterns = 0;
  if (o.projector) {
    c.projector = gray_code_projector(o.projector_width, o.projector_height, camera_distance, 0.6 * o.holder_mm,
                                      look_at(on_sphere(camera_distance, 30 * kDeg, 90 * kDeg)), 0.005);
    patterns = GrayCodePatterns(o.projector_width, o.projector_height).count();
  }
  // Standards in the holder's corners, clear of a sample of up to holder − 2 × 9 mm across.
  const double corner = 0.5 * o.holder_mm - 5;
  const double reflectances[4] = {0.03, 0.10, 0.30, 0.97};
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int k = 0; k < 4; ++k) {
    const std::string id = "s" + std::to_string(static_cast<int>(std::lround(100 * reflectances[k])));
    c.standards.push_back({id, {id, {380, 780}, {reflectances[k], reflectances[k]}}, corners[k][0] * corner, corners[k][1] * corner, 8});
  }

  if (o.markers) {
    c.marker_dictionary = "DICT_4X4_50";
    const double size = 0.12 * o.holder_mm, half_white = 0.5 * size * 8 / 6;  // 4 × 4 bits, a border cell and a quiet-zone cell each side
    const double r = 0.3 * o.holder_mm + 1 + half_white;  // the square inside is 0.6 × the holder
    int id = 0;
    for (const bool along_y : {true, false})
      for (const double side : {-1.0, 1.0})
        for (const double along : {-0.5, 0.0, 0.5}) c.markers.push_back({id++, along_y ? side * r : along * r, along_y ? along * r : side * r, size});
  }

  // The frame plan: per camera and turntable step, one file with every frame of that view.
  for (std::uint32_t s = 0; s < o.turntable_steps; ++s)
    for (const CaptureCamera& cam : c.cameras) {
      const std::string file = cam.id + "_step" + std::to_string(s) + ".tif";
      std::uint32_t page = 0;
      for (std::uint32_t k = 0; k < o.white_leds; ++k)
        for (std::uint32_t e = 0; e < o.exposures; ++e)
          c.frames.push_back({file, page++, cam.id, "w" + std::to_string(k), "", s, o.shortest_exposure_s * std::pow(4.0, e), -1});
      for (std::uint32_t k = 0; k < o.filtered_leds; ++k)
        for (const CaptureFilter& f : c.filters) c.frames.push_back({file, page++, cam.id, "c" + std::to_string(k), f.id, s, 0.05, -1});
      for (std::size_t p = 0; p < patterns; ++p) c.frames.push_back({file, page++, cam.id, "", "", s, 0.02, static_cast<int>(p)});
      if (o.dark_frames) {  // the lens capped: black level, dark current and read noise only
        for (double t : dark_frame_times(o.exposures, o.shortest_exposure_s, {o.filtered_leds > 0 && o.filters > 0 ? 0.05 : 0.0, patterns > 0 ? 0.02 : 0.0})) c.frames.push_back({file, page++, cam.id, "", "", s, t, -1, true});
      }
    }
  c.truth = "truth.spax";
  return c;
}

}  // namespace spax
