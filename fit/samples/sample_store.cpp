#include "fit/samples/sample_store.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <map>

#include "render/device/capture_geometry.hpp"
#include "render/surface/heightfield.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

constexpr double kFacing = 0.1;  // cos of the steepest angle kept, to the raster's normal
constexpr std::size_t kMarginCells = 2;  // around shadow and occlusion edges, cells left out

// Per texel, what a direction toward a device point sees: blocked or not, the unit direction, the distance.
// A sample reads the 2 × 2 pixels around its projection, and each pixel sees ±½ pixel around
// its centre: 1.5 pixels from the projected point, on the surface (stretched by 1 / cos θo along
// the view's azimuth), is what the value mixes in.
constexpr double kSupportPixels = 1.5;

// Whether a sample's pixel support stays on the raster: at (x, y) mm from the nearest vertical
// and horizontal edges, seen along `view` (holder frame) from `mm_per_pixel` at the surface.
// What lies beyond the raster (the holder, its markers, an unmeasured rim) is not the sample's,
// and a value that mixes it in fits no model of the texel.
bool support_on_raster(const Eigen::Vector3f& view, const Eigen::Vector3d& normal, double mm_per_pixel, double edge_x_mm, double edge_y_mm) {
  const double radius = kSupportPixels * mm_per_pixel;
  if (radius * 10 < std::min(edge_x_mm, edge_y_mm)) return true;  // far from both edges, even at cos θo = 0.1
  const Eigen::Vector3d v = view.cast<double>();
  const double cos_o = std::max(v.dot(normal), 0.1);
  Eigen::Vector2d azimuth(v.x(), v.y());
  azimuth = azimuth.norm() > 1e-9 ? Eigen::Vector2d(azimuth.normalized()) : Eigen::Vector2d::UnitX();
  // The support's ellipse: semi-axis radius / cos θo along the azimuth, radius across it; its
  // half-extents along x and y.
  const double a = radius / cos_o, b = radius;
  const double extent_x = std::sqrt(a * a * azimuth.x() * azimuth.x() + b * b * azimuth.y() * azimuth.y());
  const double extent_y = std::sqrt(a * a * azimuth.y() * azimuth.y() + b * b * azimuth.x() * azimuth.x());
  return extent_x < edge_x_mm && extent_y < edge_y_mm;
}

struct Toward {
  std::vector<char> clear;
  std::vector<Eigen::Vector3f> direction;
  std::vector<float> distance;
};

}  // namespace

LitFrames lit_frames(const Capture& c, const CaptureCalibration& cal, const std::function<bool(const CalibratedFrame&)>& use, std::vector<SampleBand>& bands) {
  std::map<std::pair<std::string, std::string>, std::uint16_t> band_of;
  for (std::size_t b = 0; b < bands.size(); ++b) band_of.emplace(std::make_pair(bands[b].light_kind, bands[b].filter), static_cast<std::uint16_t>(b));
  std::map<std::tuple<char, std::string, std::uint32_t>, std::size_t> source_of;  // ('c' or 'l', id, step)
  LitFrames out;
  auto source = [&](char kind, const std::string& id, std::uint32_t step, const Eigen::Vector3d& point) {
    auto [it, fresh] = source_of.try_emplace({kind, id, step}, out.sources.size());
    if (fresh) out.sources.push_back(point), out.camera_source.push_back(kind == 'c');
    return it->second;
  };
  for (const CalibratedFrame& f : cal.frames) {
    if (!f.calibrated || (use && !use(f))) continue;
    const CaptureLight& light = capture_item(c.lights, f.light, "light");
    const CaptureCamera& camera = capture_item(c.cameras, f.camera, "camera");
    const auto key = std::make_pair(light.kind, f.filter);
    if (!band_of.count(key)) {
      band_of.emplace(key, static_cast<std::uint16_t>(bands.size()));
      bands.push_back({light.kind, f.filter, f.filter.empty() ? 0.0 : capture_item(c.filters, f.filter, "filter").centre_nm});
    }
    const StepFrame step = step_frame(c, f.step);
    out.frames.push_back({&f, &camera, band_of.at(key), source('c', f.camera, f.step, step.point(camera.pose.translation)),
                          source('l', f.light, f.step, step.point(light.position)), step});
  }
  if (out.frames.empty()) throw InputError("sample store: the calibration holds no lit frame");
  return out;
}

void gather_samples(SampleStore& store, std::vector<std::vector<Sample>>& per_texel) {
  store.offsets.assign(per_texel.size() + 1, 0);
  for (std::size_t t = 0; t < per_texel.size(); ++t) store.offsets[t + 1] = store.offsets[t] + per_texel[t].size();
  store.samples.reserve(store.offsets.back());
  for (auto& v : per_texel) store.samples.insert(store.samples.end(), v.begin(), v.end()), std::vector<Sample>().swap(v);  // freed as copied
}

std::uint16_t white_band(const std::vector<SampleBand>& bands) {
  for (std::size_t b = 0; b < bands.size(); ++b)
    if (bands[b].light_kind == "white") return static_cast<std::uint16_t>(b);
  return 0;
}

SampleStore build_sample_store(const Capture& c, const CaptureCalibration& cal, const HeightRaster& r,
                               const std::function<bool(const CalibratedFrame&)>& use, std::size_t row_begin, std::size_t row_end) {
  const Heightfield hf(r.width, r.height, r.pitch_mm, r.height_mm);
  const std::vector<float> normals = raster_normals(r);
  row_end = std::min(row_end, r.height);
  if (row_begin >= row_end) throw std::invalid_argument("build_sample_store: an empty row range");
  const std::size_t texels = r.width * (row_end - row_begin);  // local texel t is cell row_begin · width + t
  auto point_of = [&](std::size_t t) {  // holder frame, centred
    const std::size_t x = t % r.width, y = row_begin + t / r.width;
    return Eigen::Vector3d(r.origin_x_mm + static_cast<double>(x) * r.pitch_mm, r.origin_y_mm + static_cast<double>(y) * r.pitch_mm, r.height_mm[y * r.width + x]);
  };
  const Eigen::Vector3d offset(r.origin_x_mm, r.origin_y_mm, 0);  // heightfield coordinates = holder − offset
  const double epsilon = 1e-3 * r.pitch_mm;
  // Directions and blocking toward a device point for the tile's cells, computed with halo rows
  // on either side: a cell within kMarginCells of a blocked one counts as blocked too, since the pixels a
  // sample interpolates straddle a shadow or occlusion edge there (and the raster's edges are uncertain).
  const std::size_t halo_begin = row_begin > kMarginCells ? row_begin - kMarginCells : 0, halo_end = std::min(row_end + kMarginCells, r.height);
  const std::size_t halo_texels = r.width * (halo_end - halo_begin), inner = (row_begin - halo_begin) * r.width;
  auto compute_toward = [&](const Eigen::Vector3d& source) {
    std::vector<char> clear(halo_texels, 0);
    Toward to{std::vector<char>(texels, 0), std::vector<Eigen::Vector3f>(texels), std::vector<float>(texels)};
    parallel_for(halo_texels, [&](std::size_t b, std::size_t e) {
      for (std::size_t h = b; h < e; ++h) {
        const std::size_t x = h % r.width, y = halo_begin + h / r.width, g = y * r.width + x;
        const Eigen::Vector3d p(r.origin_x_mm + static_cast<double>(x) * r.pitch_mm, r.origin_y_mm + static_cast<double>(y) * r.pitch_mm, r.height_mm[g]);
        const Eigen::Vector3d n(normals[3 * g], normals[3 * g + 1], normals[3 * g + 2]);
        const Eigen::Vector3d d = source - p;
        const double distance = d.norm();
        const Eigen::Vector3d w = d / distance;
        if (h >= inner && h < inner + texels) to.direction[h - inner] = w.cast<float>(), to.distance[h - inner] = static_cast<float>(distance);
        if (w.dot(n) < kFacing) continue;
        clear[h] = !hf.occluded({p - offset + 4 * epsilon * n, w}, epsilon, distance);
      }
    });
    for (std::size_t t = 0; t < texels; ++t) {
      const long x = static_cast<long>(t % r.width), y = static_cast<long>(row_begin + t / r.width), m = static_cast<long>(kMarginCells);
      bool c = true;
      for (long dy = -m; dy <= m && c; ++dy)
        for (long dx = -m; dx <= m && c; ++dx) {
          const long nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= static_cast<long>(r.width) || ny >= static_cast<long>(r.height)) continue;
          c = clear[static_cast<std::size_t>(ny - static_cast<long>(halo_begin)) * r.width + static_cast<std::size_t>(nx)];
        }
      to.clear[t] = c;
    }
    return to;
  };

  SampleStore store;
  store.width = r.width, store.height = row_end - row_begin;
  const LitFrames lit_frames_of = lit_frames(c, cal, use, store.bands);
  std::vector<Toward> toward;  // per source: the blocking toward it, computed once
  for (const Eigen::Vector3d& source : lit_frames_of.sources) toward.push_back(compute_toward(source));

  // Per texel, every frame that sees it lit: sampled bilinearly where all four pixels are clean.
  std::vector<Eigen::Vector3d> points(texels);
  for (std::size_t t = 0; t < texels; ++t) points[t] = point_of(t);
  sample_lit_frames(lit_frames_of, texels, lit_frames_of.frames.size(), [&](const LitFrame& lf, const FramePixels& px, std::size_t t) -> std::optional<Sample> {
    const Toward &view = toward[lf.view], &lit = toward[lf.light];
    if (!view.clear[t] || !lit.clear[t]) return std::nullopt;
    const std::optional<Eigen::Vector2d> pixel = project_to_camera(*lf.camera, points[t], lf.step);
    if (!pixel) return std::nullopt;
    const std::size_t cx = t % r.width, cy = row_begin + t / r.width;
    const double edge_x = (static_cast<double>(std::min(cx, r.width - 1 - cx)) + 0.5) * r.pitch_mm;
    const double edge_y = (static_cast<double>(std::min(cy, r.height - 1 - cy)) + 0.5) * r.pitch_mm;
    const Eigen::Vector3d normal(normals[3 * (cy * r.width + cx)], normals[3 * (cy * r.width + cx) + 1], normals[3 * (cy * r.width + cx) + 2]);
    if (!support_on_raster(view.direction[t], normal, view.distance[t] / lf.camera->focal_px, edge_x, edge_y)) return std::nullopt;
    const std::optional<PixelValue> sample = bilinear_pixel(px, lf.frame->width, lf.frame->height, *pixel);
    if (!sample) return std::nullopt;
    return lit_sample(lit.direction[t], view.direction[t], *sample, lit.distance[t], lf.band);
  }, store);
  return store;
}

}  // namespace spax
