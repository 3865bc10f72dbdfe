#include "fit/geometry/geometry_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "render/device/holder_markers.hpp"
#include "spectral/bytes.hpp"
#include "spectral/error.hpp"
#include "spectral/stage_clock.hpp"

namespace spax {

DecodedView decode_view(const Capture& capture, const FrameReader& read, const std::string& camera, std::uint32_t step, const DecodeOptions& options,
                        std::uint32_t position) {
  if (!capture.projector) throw InputError("geometry: the capture has no projector, so there is no structured light to decode");
  const GrayCodePatterns patterns(capture.projector->width, capture.projector->height);
  Capture only = capture;
  std::vector<std::size_t> source;
  only.frames.clear();
  only.cameras = {capture_item(capture.cameras, camera, "camera")};
  for (std::size_t i = 0; i < capture.frames.size(); ++i)
    if (capture.frames[i].camera == camera &&
        (capture.frames[i].dark || (capture.frames[i].pattern >= 0 && capture.frames[i].step == step && capture.frames[i].projector_position == position)))
      only.frames.push_back(capture.frames[i]), source.push_back(i);
  const CaptureCalibration cal = calibrate_capture(only, [&](std::size_t i) { return read(source[i]); });
  std::vector<const CalibratedFrame*> slots(patterns.count(), nullptr);
  for (const CalibratedFrame& f : cal.frames)
    if (f.pattern >= 0 && static_cast<std::size_t>(f.pattern) < patterns.count()) slots[static_cast<std::size_t>(f.pattern)] = &f;
  std::vector<PatternFrame> frames;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!slots[i])
      throw InputError("geometry: camera " + camera + ", turntable step " + std::to_string(step) +
                       (position ? ", projector position " + std::to_string(position) : std::string()) + " has no frame of pattern " + std::to_string(i) +
                       " (" + patterns.pattern(i).name() + ")");
    frames.push_back({slots[i]->value, slots[i]->variance});
  }
  return decode_gray_code(patterns, frames, options);
}

GeometryResult reconstruct_geometry(const Capture& capture, const FrameReader& read, const GeometryOptions& o, const RankShare& share) {
  if (!capture.projector) throw InputError("geometry: the capture has no projector, so there is no structured light to decode");
  // One view (camera, turntable step, projector position) at a time, so that memory holds one
  // view's patterns.
  std::set<std::tuple<std::string, std::uint32_t, std::uint32_t>> views;  // in the order the points are joined
  for (const CaptureFrame& f : capture.frames)
    if (f.pattern >= 0) views.insert({f.camera, f.step, f.projector_position});
  if (views.size() > 65535) throw InputError("geometry: " + std::to_string(views.size()) + " views; at most 65535");
  if (views.empty()) throw InputError("geometry: the capture has no pattern frames");
  GeometryResult out;
  StageClock clock;
  std::vector<SurfacePoint> all;
  const std::vector<std::tuple<std::string, std::uint32_t, std::uint32_t>> list(views.begin(), views.end());
  auto compute = [&](std::size_t i) {
    const auto& [camera, step, position] = list[i];
    const DecodedView decoded = decode_view(capture, read, camera, step, o.decode, position);
    const std::vector<SurfacePoint> points =
        triangulate_view(capture, capture_item(capture.cameras, camera, "camera"), step, decoded, o.max_gap_mm, position);
    std::uint64_t shadowed = 0, uncertain = 0;
    for (std::uint8_t s : decoded.state) shadowed += s == kShadowed, uncertain += s == kUncertainBit;
    std::string bytes;
    for (std::uint64_t v : {static_cast<std::uint64_t>(decoded.decoded), shadowed, uncertain, static_cast<std::uint64_t>(points.size())}) put(bytes, v);
    for (const SurfacePoint& p : points) put(bytes, p.position.x()), put(bytes, p.position.y()), put(bytes, p.position.z()), put(bytes, p.gap_mm);
    return bytes;
  };
  share_items(share, list.size(), compute, [&](std::size_t i, const std::string& bytes) {
    ByteReader in(bytes);
    GeometryResult::View stats{std::get<0>(list[i]), std::get<1>(list[i]), std::get<2>(list[i]), 0, 0, 0, 0};
    stats.decoded = in.get<std::uint64_t>(), stats.shadowed = in.get<std::uint64_t>(), stats.uncertain = in.get<std::uint64_t>(), stats.points = in.get<std::uint64_t>();
    out.views.push_back(stats);
    for (std::size_t k = 0; k < stats.points; ++k) {
      SurfacePoint p;
      p.position.x() = in.get<double>(), p.position.y() = in.get<double>(), p.position.z() = in.get<double>(), p.gap_mm = in.get<float>();
      p.view = static_cast<std::uint16_t>(i);
      all.push_back(p);
    }
  });
  std::size_t decoded = 0;
  for (const auto& v : out.views) decoded += v.decoded;
  if (decoded == 0) throw InputError("geometry: no camera pixel decoded to a projector pixel (is the projector lighting the sample?)");
  if (all.size() < 3)
    throw InputError("geometry: " + std::to_string(decoded) + " pixels decoded, but no camera ray met its projector ray within " +
                     format_number(o.max_gap_mm) + " mm: are the camera and projector poses in the manifest right?");
  out.views_seconds = clock.lap();
  // A whole object's views differ in how densely they sample the surface and where: outliers are
  // judged within each view, fragments kept where two views agree (see remove_outliers).
  OutlierOptions outliers;
  if (!o.raster) {
    outliers.per_view = true, outliers.agreeing_views = 2;
    if (capture.holder_mm > 0) std::erase_if(all, [&](const SurfacePoint& p) { return p.position.z() < o.support_clearance_mm; });
    if (all.size() < 3) throw InputError("geometry: every point lies on the support (below " + format_number(o.support_clearance_mm) + " mm): is an object in the capture?");
  }
  out.points = remove_outliers(all, outliers);
  out.outliers = all.size() - out.points.size();
  std::vector<SurfacePoint>().swap(all);  // 32 bytes a point: 256 MB at 1024² cameras

  out.point_count = out.points.size();
  if (!o.raster) {
    out.cloud_seconds = clock.lap();
    return out;
  }
  double extent = o.extent_mm;
  if (extent <= 0) extent = sample_square_mm(capture);
  std::vector<Eigen::Vector3d> xyz;
  xyz.reserve(out.points.size());
  for (const SurfacePoint& p : out.points) xyz.push_back(p.position);
  if (!o.keep_points) std::vector<SurfacePoint>().swap(out.points);
  out.raster = grid_heights(xyz, o.pitch_mm, extent);
  out.cloud_seconds = clock.lap();
  return out;
}

}  // namespace spax
