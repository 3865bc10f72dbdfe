#include "render/device/virtual_scanner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

#include "render/device/capture_geometry.hpp"
#include "render/device/gray_code.hpp"
#include "render/device/holder_markers.hpp"
#include "render/material/heightfield_surface.hpp"
#include "render/material/object_surface.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

constexpr double kLedRadius = 400;         // mm: intensity 1 gives the reference irradiance here
constexpr int kMarkerSubpixels = 8;  // marker pixels average 8 × 8 rays over their area

}  // namespace

std::vector<double> frame_electrons(const AppearanceSurface& surface, const Vec3& offset, const Capture& capture, const CaptureFrame& frame,
                                    const SimulationOptions& options) {
  const Representation& rep = surface.representation();
  const WavelengthGrid& grid = rep.grid();
  const CaptureCamera& cam = capture_item(capture.cameras, frame.camera, "camera");
  if (frame.dark) return std::vector<double>(std::size_t(cam.width) * cam.height, 0.0);  // the sensor adds dark current
  const CaptureLight* light = frame.light.empty() ? nullptr : &capture_item(capture.lights, frame.light, "light");
  const CaptureFilter* filter = frame.filter.empty() ? nullptr : &capture_item(capture.filters, frame.filter, "filter");
  if (!light && (!capture.projector || frame.pattern < 0)) throw InputError("capture: a frame without light or projector pattern");
  if (frame.step >= capture.turntable_deg.size()) throw InputError("capture: turntable step beyond the angles");
  const CaptureLight* reference = nullptr;
  for (const CaptureLight& l : capture.lights)
    if (l.kind == "white") reference = reference ? reference : &l;
  if (!reference) throw InputError("capture: no white LED to calibrate the exposure scale against");

  // Electrons = scale · π f · E/E_ref: a white diffuser facing a white LED at 400 mm for 4 ms gets
  // options.white_electrons. The projector's lamp is taken to be the white LED's spectrum.
  const std::vector<double> response = band_response(light ? light->spd : reference->spd, filter, cam.qe, grid);
  double reference_sum = 0;
  for (double v : band_response(reference->spd, nullptr, cam.qe, grid)) reference_sum += v;
  const double scale = options.white_electrons * frame.exposure_s / kReferenceExposure / reference_sum;
  std::vector<double> standard_response(capture.standards.size(), 0.0);
  for (std::size_t s = 0; s < capture.standards.size(); ++s)
    for (std::size_t k = 0; k < grid.count; ++k) standard_response[s] += response[k] * capture.standards[s].reflectance.at(grid[k], Extrapolation::Clamp);
  double flat_response = 0;
  for (double v : response) flat_response += v;

  // Everything in the surface's frame: the turntable turned the sample by θ, so the device turns
  // by −θ; the sample is centred on the turntable axis (`offset`: where the axis meets z = 0).
  const StepFrame step = step_frame(capture, frame.step);
  auto to_sample = [&](const Vec3& device_point) -> Vec3 { return step.point(device_point) + offset; };
  const bool projected = !light;
  const Pose* projector_pose = projected ? &projector_pose_of(capture, frame) : nullptr;
  const Vec3 source = projected ? to_sample(projector_pose->translation) : to_sample(light->position);
  const double intensity = projected ? 1.0 : light->intensity;
  std::optional<GrayCodePatterns> patterns;
  if (projected) patterns.emplace(capture.projector->width, capture.projector->height);

  const HolderPrint print(capture);
  // A real pixel integrates over its area: where a pixel's centre lands near a marker, the
  // print is averaged over sub-pixel rays to the holder plane, so edges fall between pixels as
  // they would on a sensor (the markers' corners are then found to a fraction of a pixel).
  auto print_reflectance = [&](std::uint32_t px, std::uint32_t py, const Vec3& q) -> std::optional<double> {
    if (print.empty()) return std::nullopt;
    double footprint = 0;  // mm per pixel here, from the neighbouring pixels' hits
    for (const auto& [dx, dy] : {std::pair{1.5, 0.5}, std::pair{0.5, 1.5}}) {
      Vec3 n;
      footprint = hit_holder_plane(camera_ray(cam, px + dx, py + dy, step), n) ? std::max(footprint, (n - q).norm()) : INFINITY;
    }
    if (!print.near(q.x(), q.y(), std::min(footprint, 0.1 * capture.holder_mm))) return std::nullopt;
    auto at = [&](double x, double y) {
      Vec3 p;
      return hit_holder_plane(camera_ray(cam, x, y, step), p) ? print.reflectance(p.x(), p.y()).value_or(kHolderReflectance) : kHolderReflectance;
    };
    // Cells are larger than pixels: a pixel whose corners all see one value lies inside a cell.
    const double centre = at(px + 0.5, py + 0.5);
    if (at(px, py) == centre && at(px + 1, py) == centre && at(px, py + 1) == centre && at(px + 1, py + 1) == centre) return centre;
    double sum = 0;
    for (int sy = 0; sy < kMarkerSubpixels; ++sy)
      for (int sx = 0; sx < kMarkerSubpixels; ++sx) sum += at(px + (sx + 0.5) / kMarkerSubpixels, py + (sy + 0.5) / kMarkerSubpixels);
    return sum / (kMarkerSubpixels * kMarkerSubpixels);
  };

  const double epsilon = surface.epsilon();
  std::vector<double> out(std::size_t(cam.width) * cam.height, 0.0);
  std::vector<double> c(rep.basis_count());
  for (std::uint32_t py = 0; py < cam.height; ++py)
    for (std::uint32_t px = 0; px < cam.width; ++px) {
      const PixelRay pixel = camera_ray(cam, px + 0.5, py + 0.5, step);
      const Vec3 eye = pixel.origin + offset, direction = pixel.direction;
      const Ray ray{eye, direction};
      Vec3 point, normal(0, 0, 1), offset_normal(0, 0, 1);
      double f_response = 0;  // Σ_k f(λ_k) · response_k, with f the BRDF times π
      // The nearest texel, in the frame the surface gives it (a sensor pixel averages far more
      // than a texel's filter would change).
      const std::optional<AppearanceHit> hit = surface.intersect(ray, TextureFilter::Nearest);
      double plane_response = -1;
      if (hit) {
        point = hit->position;
        normal = hit->normal, offset_normal = hit->offset_normal;
      } else {
        if (direction.z() >= 0 || capture.holder_mm <= 0) continue;  // no holder: a black background
        point = eye - eye.z() / direction.z() * direction;  // the holder plane z = 0
        const Vec3 q = point - offset;
        if (std::abs(q.x()) > 0.5 * capture.holder_mm || std::abs(q.y()) > 0.5 * capture.holder_mm) continue;
        plane_response = print_reflectance(px, py, q).value_or(kHolderReflectance) * flat_response;
        for (std::size_t s = 0; s < capture.standards.size(); ++s) {
          const CaptureStandard& st = capture.standards[s];
          if (std::abs(q.x() - st.x_mm) <= 0.5 * st.size_mm && std::abs(q.y() - st.y_mm) <= 0.5 * st.size_mm) plane_response = standard_response[s];
        }
      }
      // π f · response for light arriving along wi (Lambertian plane points: ρ · response).
      auto reflected = [&](const Vec3& wi) {
        if (plane_response >= 0) return plane_response;
        const LocalFrame& shading = hit->frames[0];
        const std::size_t texel = static_cast<std::size_t>(hit->texel), tx = texel % rep.width(), ty = texel / rep.width();
        rep.weights(tx, ty, shading.to_local(wi), shading.to_local(-direction), c);
        double total = 0;
        for (std::size_t j = 0; j < c.size(); ++j) {
          const auto b = rep.basis(tx, ty, j);
          double sum = 0;
          for (std::size_t k = 0; k < grid.count; ++k) sum += b[k] * response[k];
          total += M_PI * c[j] * sum;
        }
        return total;
      };
      double& value = out[std::size_t(py) * cam.width + px];
      const double falloff = pixel.falloff;
      // Room light in pattern frames: a dim, unshadowed light along each point's normal.
      if (projected && capture.projector->ambient > 0) value += falloff * scale * capture.projector->ambient * reflected(normal);
      const Vec3 to_source = source - point;
      const double distance = to_source.norm();
      const Vec3 wi = to_source / distance;
      const double cos_i = wi.dot(normal);
      if (cos_i <= 0) continue;
      if (surface.occluded({point + epsilon * offset_normal, wi}, distance)) continue;
      double lit = 1.0;
      if (projected) {
        // Which projector pixel lights this point, and is it on in this pattern?
        const CaptureProjector& p = *capture.projector;
        const Vec3 local = projector_pose->rotation.transpose() * (step.device_point(point - offset) - projector_pose->translation);
        if (local.z() <= 0) continue;
        const double u = p.focal_px * local.x() / local.z() + p.cx, v = p.focal_px * local.y() / local.z() + p.cy;
        if (u < 0 || v < 0 || u >= p.width || v >= p.height) continue;
        lit = patterns->lit(static_cast<std::size_t>(frame.pattern), static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(v))
                  ? 1.0 : p.black_level;
      }
      f_response = reflected(wi);
      const double irradiance = intensity * cos_i * (kLedRadius / distance) * (kLedRadius / distance);
      value += falloff * scale * lit * irradiance * f_response;
    }
  return out;
}

std::vector<std::uint16_t> frame_readings(const std::vector<double>& electrons, const Capture& capture, std::size_t f, const SimulationOptions& options) {
  const CaptureFrame& frame = capture.frames[f];
  const CaptureCamera& cam = capture_item(capture.cameras, frame.camera, "camera");
  std::vector<std::uint16_t> dn(electrons.size());
  // One generator per frame, seeded from (seed, frame): the same numbers for any thread count.
  std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ull + f);
  for (std::size_t i = 0; i < electrons.size(); ++i) {
    if (options.noise) {
      dn[i] = cam.sensor.sample(electrons[i], frame.exposure_s, rng);
    } else {
      const double mean = std::min(cam.sensor.mean_dn(std::min(electrons[i], cam.sensor.full_well), frame.exposure_s), cam.sensor.max_dn());
      dn[i] = static_cast<std::uint16_t>(std::lround(mean));
    }
  }
  return dn;
}

std::vector<std::vector<std::uint16_t>> simulate_frames(const AppearanceSurface& surface, const Vec3& offset, const Capture& capture,
                                                        const std::vector<std::size_t>& indices, const SimulationOptions& options) {
  std::vector<std::vector<std::uint16_t>> frames(indices.size());
  std::atomic<std::size_t> done{0};
  parallel_for(indices.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const std::size_t f = indices[i];
      frames[i] = frame_readings(frame_electrons(surface, offset, capture, capture.frames[f], options), capture, f, options);
      const std::size_t n = ++done;
      if (options.progress && begin == 0) options.progress(static_cast<double>(n) / static_cast<double>(indices.size()));
    }
  });
  return frames;
}

namespace {
Vec3 heightfield_offset(const Material& material) {
  return Vec3(0.5 * material.heightfield.extent_x(), 0.5 * material.heightfield.extent_y(), 0.0);
}
std::vector<std::size_t> all_frames(const Capture& capture) {
  std::vector<std::size_t> indices(capture.frames.size());
  for (std::size_t f = 0; f < indices.size(); ++f) indices[f] = f;
  return indices;
}
}  // namespace

std::vector<double> frame_electrons(const Material& material, const Capture& capture, const CaptureFrame& frame, const SimulationOptions& options) {
  return frame_electrons(HeightfieldSurface(material), heightfield_offset(material), capture, frame, options);
}

std::vector<std::vector<std::uint16_t>> simulate_frames(const Material& material, const Capture& capture, const SimulationOptions& options) {
  return simulate_frames(HeightfieldSurface(material), heightfield_offset(material), capture, all_frames(capture), options);
}

std::vector<std::vector<std::uint16_t>> simulate_frames(const Object& object, const Capture& capture, const SimulationOptions& options) {
  return simulate_frames(ObjectSurface(object), Vec3::Zero(), capture, all_frames(capture), options);
}

}  // namespace spax
