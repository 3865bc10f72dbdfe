#include "render/device/dome.hpp"

#include <algorithm>
#include <cmath>

#include "render/device/device_parts.hpp"
#include "render/device/gray_code.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"

namespace spax {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kRadius = 650;  // mm
constexpr double kLedReference = 400;  // mm: a light of intensity 1 gives the reference irradiance there

// Cameras per ring: one at the zenith, the rest on rings at inclinations 75°·i/R, each ring's
// count in proportion to its circumference, as even as the hemisphere allows.
std::vector<std::pair<double, std::uint32_t>> rings(std::uint32_t cameras) {
  std::vector<std::pair<double, std::uint32_t>> out = {{0.0, 1}};
  if (cameras == 1) return out;
  const std::uint32_t on_rings = cameras - 1;
  const std::uint32_t count = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(std::sqrt(on_rings / 2.4))));
  double total = 0;
  for (std::uint32_t i = 1; i <= count; ++i) total += std::sin(75 * kDeg * i / count);
  std::uint32_t placed = 0;
  for (std::uint32_t i = 1; i <= count; ++i) {
    const double inclination = 75 * kDeg * i / count;
    const std::uint32_t n = i == count ? on_rings - placed
                                       : std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(on_rings * std::sin(inclination) / total)));
    out.push_back({inclination, n});
    placed += n;
  }
  return out;
}

}  // namespace

Capture dome_capture_plan(const DomeOptions& o) {
  if (o.resolution < 8 || o.resolution > 8192) throw InputError("--resolution " + std::to_string(o.resolution) + " must be 8..8192");
  if (o.cameras < 1 || o.cameras > 400) throw InputError("--cameras " + std::to_string(o.cameras) + " must be 1..400");
  if (o.exposures < 1 || o.exposures > 8) throw InputError("--exposures must be 1..8");
  if (!(o.shortest_exposure_s >= 1e-6 && o.shortest_exposure_s <= 10)) throw InputError("--shortest-exposure must be 1e-6 .. 10 s");
  if (o.filters > 64) throw InputError("--filters must be 0..64");
  if (o.projector && (o.projector_positions < 1 || o.projector_positions > 16)) throw InputError("--projector-positions must be 1..16");

  Capture c;
  c.device = "builtin:dome";
  c.holder_mm = 0;  // the object stands in the dark
  c.turntable_deg = {0.0};
  const Eigen::Vector3d aim(0, 0, 0.5 * kDomeVolumeHeightMm);
  const double half_field = 0.55 * kDomeVolumeDiameterMm;  // the volume and a margin
  const double focal = 0.5 * o.resolution * kRadius / half_field;
  const SampledSpectrum flash = illuminant_by_name("LED-B3");
  std::uint32_t k = 0;
  for (const auto& [inclination, count] : rings(o.cameras))
    for (std::uint32_t j = 0; j < count; ++j, ++k) {
      // Rings staggered by half a step, so no two rings' cameras line up in azimuth.
      const double azimuth = 2 * M_PI * (j + 0.5 * (k % 2)) / count;
      const Eigen::Vector3d eye = aim + on_sphere(kRadius, inclination, azimuth);
      c.cameras.push_back(machine_vision_camera("cam" + std::to_string(k), o.resolution, focal, look_at(eye, aim)));
      // The camera's flash, 40 mm above its lens (image up), bright enough to give the
      // reference irradiance at the centre.
      const Pose& pose = c.cameras.back().pose;
      const Eigen::Vector3d at = eye - 40 * pose.rotation.col(1);
      const double d = (at - aim).norm();
      c.lights.push_back({"flash" + std::to_string(k), "white", at, flash, (d / kLedReference) * (d / kLedReference)});
    }
  c.filters = filter_wheel(o.filters);
  std::size_t patterns = 0;
  if (o.projector) {
    CaptureProjector p = gray_code_projector(o.projector_width, o.projector_height, kRadius, 0.55 * kDomeVolumeDiameterMm, Pose{}, 0.0);  // the dome is dark
    for (std::uint32_t i = 0; i < o.projector_positions; ++i) {
      const bool low = i < 5;
      const double inclination = (low ? 75 : 20) * kDeg, azimuth = low ? 60.0 * i * kDeg : (90.0 + 180.0 * (i - 5)) * kDeg + 30 * kDeg * ((i - 5) / 2);
      const Pose pose = look_at(aim + on_sphere(kRadius, inclination, azimuth), aim);
      if (i == 0) p.pose = pose;
      else p.positions.push_back(pose);
    }
    c.projector = p;
    patterns = GrayCodePatterns(o.projector_width, o.projector_height).count();
  }
  const double filtered_exposure = 0.05, pattern_exposure = 0.02;
  const std::vector<double> times = dark_frame_times(o.exposures, o.shortest_exposure_s, {c.filters.empty() ? 0.0 : filtered_exposure, patterns ? pattern_exposure : 0.0});
  // The frame plan: per camera one file, with every frame of that view.
  for (const CaptureCamera& cam : c.cameras) {
    const std::string file = cam.id + ".tif";
    std::uint32_t page = 0;
    for (const CaptureLight& light : c.lights) {
      for (std::uint32_t e = 0; e < o.exposures; ++e)
        c.frames.push_back({file, page++, cam.id, light.id, "", 0, o.shortest_exposure_s * std::pow(4.0, e), -1});
      for (const CaptureFilter& f : c.filters) c.frames.push_back({file, page++, cam.id, light.id, f.id, 0, filtered_exposure, -1});
    }
    for (std::uint32_t position = 0; position < (o.projector ? o.projector_positions : 0); ++position)
      for (std::size_t pattern = 0; pattern < patterns; ++pattern) {
        CaptureFrame frame{file, page++, cam.id, "", "", 0, pattern_exposure, static_cast<int>(pattern)};
        frame.projector_position = position;
        c.frames.push_back(frame);
      }
    if (o.dark_frames)
      for (double t : times) c.frames.push_back({file, page++, cam.id, "", "", 0, t, -1, true});
  }
  return c;
}

}  // namespace spax
