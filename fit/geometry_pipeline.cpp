#include "fit/geometry_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "spectral/error.hpp"

namespace spax {

GeometryResult reconstruct_geometry(const Capture& capture, const FrameReader& read, const GeometryOptions& o) {
  if (!capture.projector) throw InputError("geometry: the capture has no projector, so there is no structured light to decode");
  const GrayCodePatterns patterns(capture.projector->width, capture.projector->height);
  // Only the pattern and dark frames are needed: calibrate those (no standards involved), one
  // view (camera, turntable step) at a time with its camera's dark frames, so that memory holds
  // one view's patterns, not the capture's.
  std::set<std::pair<std::string, std::uint32_t>> views;  // in the order the points are joined
  for (const CaptureFrame& f : capture.frames)
    if (f.pattern >= 0) views.insert({f.camera, f.step});
  if (views.empty()) throw InputError("geometry: the capture has no pattern frames");
  GeometryResult out;
  std::vector<SurfacePoint> all;
  for (const auto& view : views) {
    Capture only = capture;
    std::vector<std::size_t> source;
    only.frames.clear();
    only.cameras = {capture_item(capture.cameras, view.first, "camera")};
    for (std::size_t i = 0; i < capture.frames.size(); ++i)
      if (capture.frames[i].camera == view.first && (capture.frames[i].dark || (capture.frames[i].pattern >= 0 && capture.frames[i].step == view.second)))
        only.frames.push_back(capture.frames[i]), source.push_back(i);
    const CaptureCalibration cal = calibrate_capture(only, [&](std::size_t i) { return read(source[i]); });
    std::vector<const CalibratedFrame*> slots(patterns.count(), nullptr);
    for (const CalibratedFrame& f : cal.frames)
      if (f.pattern >= 0 && static_cast<std::size_t>(f.pattern) < patterns.count()) slots[static_cast<std::size_t>(f.pattern)] = &f;
    std::vector<PatternFrame> frames;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      if (!slots[i])
        throw InputError("geometry: camera " + view.first + ", turntable step " + std::to_string(view.second) + " has no frame of pattern " +
                         std::to_string(i) + " (" + patterns.pattern(i).name() + ")");
      frames.push_back({slots[i]->value, slots[i]->variance});
    }
    const DecodedView decoded = decode_gray_code(patterns, frames, o.decode);
    const std::vector<SurfacePoint> points =
        triangulate_view(capture, capture_item(capture.cameras, view.first, "camera"), view.second, decoded, o.max_gap_mm);
    GeometryResult::View stats{view.first, view.second, decoded.decoded, 0, 0, points.size()};
    for (std::uint8_t s : decoded.state) stats.shadowed += s == kShadowed, stats.uncertain += s == kUncertainBit;
    out.views.push_back(stats);
    all.insert(all.end(), points.begin(), points.end());
  }
  std::size_t decoded = 0;
  for (const auto& v : out.views) decoded += v.decoded;
  if (decoded == 0) throw InputError("geometry: no camera pixel decoded to a projector pixel (is the projector lighting the sample?)");
  if (all.size() < 3)
    throw InputError("geometry: " + std::to_string(decoded) + " pixels decoded, but no camera ray met its projector ray within " +
                     format_number(o.max_gap_mm) + " mm: are the camera and projector poses in the manifest right?");
  out.points = remove_outliers(all);
  out.outliers = all.size() - out.points.size();

  double extent = o.extent_mm;
  if (extent <= 0) {
    extent = capture.holder_mm;
    for (const CaptureStandard& s : capture.standards)
      extent = std::min(extent, 2 * (std::max(std::abs(s.x_mm), std::abs(s.y_mm)) - 0.5 * s.size_mm) - 2);
  }
  std::vector<Eigen::Vector3d> xyz;
  for (const SurfacePoint& p : out.points) xyz.push_back(p.position);
  out.raster = grid_heights(xyz, o.pitch_mm, extent);
  return out;
}

}  // namespace spax
