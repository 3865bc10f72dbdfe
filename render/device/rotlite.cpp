#include "render/device/rotlite.hpp"

#include <algorithm>
#include <cmath>

#include "render/device/device_parts.hpp"
#include "render/device/gray_code.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"

namespace spax {
namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kHeadDistance = 400, kArmRadius = 300, kLedReference = 400;  // mm
}  // namespace

Capture rotlite_capture_plan(const RotliteOptions& o) {
  if (o.resolution < 8 || o.resolution > 8192) throw InputError("--resolution " + std::to_string(o.resolution) + " must be 8..8192");
  if (o.turntable_steps < 1 || o.turntable_steps > 360) throw InputError("--turntable-steps must be 1..360");
  if (o.arm_leds < 1 || o.arm_leds > 64 || o.arm_angles < 1 || o.arm_angles > 36) throw InputError("builtin:rotlite: LED counts out of range");
  if (o.exposures < 1 || o.exposures > 8) throw InputError("--exposures must be 1..8");
  if (!(o.shortest_exposure_s >= 1e-6 && o.shortest_exposure_s <= 10)) throw InputError("--shortest-exposure must be 1e-6 .. 10 s");

  Capture c;
  c.device = "builtin:rotlite";
  c.holder_mm = kRotliteVolumeDiameterMm + 20;  // the turntable's plate
  for (std::uint32_t s = 0; s < o.turntable_steps; ++s) c.turntable_deg.push_back(360.0 * s / o.turntable_steps);
  const Eigen::Vector3d aim(0, 0, 0.5 * kRotliteVolumeHeightMm);
  const double focal = 0.5 * o.resolution * kHeadDistance / (0.6 * kRotliteVolumeDiameterMm);
  // The head at azimuth 0, 30° above the horizon; cameras 75 mm either side of the projector.
  const Eigen::Vector3d head = aim + on_sphere(kHeadDistance, 60 * kDeg, 0.0);
  const Eigen::Vector3d side = Eigen::Vector3d::UnitY() * 75;
  for (int k = 0; k < 2; ++k)
    c.cameras.push_back(machine_vision_camera("cam" + std::to_string(k), o.resolution, focal, look_at(head + (k ? 1.0 : -1.0) * side, aim)));
  const SampledSpectrum white = illuminant_by_name("LED-B3");
  for (std::uint32_t a = 0; a < o.arm_angles; ++a)
    for (std::uint32_t l = 0; l < o.arm_leds; ++l) {
      const double inclination = (o.arm_leds == 1 ? 45.0 : 10.0 + 70.0 * l / (o.arm_leds - 1)) * kDeg;
      const double azimuth = (45.0 + 360.0 * a / o.arm_angles) * kDeg;  // clear of the head at 0°
      const Eigen::Vector3d at = aim + on_sphere(kArmRadius, inclination, azimuth);
      const double d = (at - aim).norm();
      c.lights.push_back({"arm" + std::to_string(a) + "_led" + std::to_string(l), "white", at, white, (d / kLedReference) * (d / kLedReference)});
    }
  std::size_t patterns = 0;
  if (o.projector) {
    c.projector = gray_code_projector(o.projector_width, o.projector_height, kHeadDistance, 0.6 * kRotliteVolumeDiameterMm, look_at(head, aim), 0.005);
    patterns = GrayCodePatterns(o.projector_width, o.projector_height).count();
  }
  const double pattern_exposure = 0.02;
  const std::vector<double> times = dark_frame_times(o.exposures, o.shortest_exposure_s, {patterns ? pattern_exposure : 0.0});
  for (std::uint32_t s = 0; s < o.turntable_steps; ++s)
    for (const CaptureCamera& cam : c.cameras) {
      const std::string file = cam.id + "_step" + std::to_string(s) + ".tif";
      std::uint32_t page = 0;
      for (const CaptureLight& light : c.lights)
        for (std::uint32_t e = 0; e < o.exposures; ++e)
          c.frames.push_back({file, page++, cam.id, light.id, "", s, o.shortest_exposure_s * std::pow(4.0, e), -1});
      for (std::size_t p = 0; p < patterns; ++p) c.frames.push_back({file, page++, cam.id, "", "", s, pattern_exposure, static_cast<int>(p)});
      if (o.dark_frames)
        for (double t : times) c.frames.push_back({file, page++, cam.id, "", "", s, t, -1, true});
    }
  return c;
}

}  // namespace spax
