#include "fit/scan/object_geometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "fit/geometry/point_normals.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/surface/tangent_field.hpp"
#include "spectral/error.hpp"

namespace spax {

double camera_sampling_mm(const Capture& capture, const GeometryResult& g) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const SurfacePoint& p : g.points) centre += p.position;
  centre /= static_cast<double>(std::max<std::size_t>(g.points.size(), 1));
  double finest = INFINITY;
  for (const auto& v : g.views) {
    const CaptureCamera& camera = capture_item(capture.cameras, v.camera, "camera");
    finest = std::min(finest, (step_frame(capture, v.step).point(camera.pose.translation) - centre).norm() / camera.focal_px);
  }
  return std::clamp(finest, 0.01, 10.0);
}

ObjectGeometry reconstruct_object(const Capture& nominal, const FrameReader& read, const ObjectGeometryOptions& o) {
  auto report = [&](const std::string& stage, double f) {
    if (o.progress) o.progress(stage, f);
  };
  ObjectGeometry r;
  // The device from its own frames: the holder's markers where there are any, else a bundle
  // adjustment to the structured light alone (a dome has nothing of known size in view).
  if (o.calibrate_device) {
    if (!nominal.markers.empty()) {
      DeviceCalibrationOptions d;
      d.progress = [&](double f) { report("device calibration", f); };
      r.device = calibrate_device(nominal, read, d);
    } else {
      StructuredLightAdjustmentOptions a;
      a.progress = [&](double f) { report("device adjustment", f); };
      r.adjusted = adjust_to_structured_light(nominal, read, a);
    }
  }
  r.capture = r.device ? r.device->capture : r.adjusted ? r.adjusted->capture : nominal;
  Capture& capture = r.capture;
  GeometryOptions g = o.geometry;
  g.raster = false;
  // A turntable without markers in view is aligned to the object's steps below, and its support
  // found after that: until then every point is kept (with the nominal turntable the support can
  // stand millimetres off z = 0).
  const bool align = o.calibrate_device && nominal.markers.empty() &&
                     std::set<double>(nominal.turntable_deg.begin(), nominal.turntable_deg.end()).size() > 1;
  const double support_clearance = g.support_clearance_mm;
  if (align) g.support_clearance_mm = -INFINITY;
  report("structured light", 0);
  r.cloud = reconstruct_geometry(capture, read, g, o.share);
  const GeometryResult& cloud = r.cloud;
  // A projector position whose views gave (almost) no point — under 1 % of a position's mean, as
  // a wrong pose's rays meet a camera's by chance — was not lit where any camera looked, or its
  // pose in the manifest is not where it stood: either way the capture is not what it says.
  std::map<std::uint32_t, std::pair<std::size_t, std::size_t>> by_position;  // decoded, points
  for (const auto& v : cloud.views) by_position[v.projector_position].first += v.decoded, by_position[v.projector_position].second += v.points;
  std::size_t all_points = 0;
  for (const auto& [position, counts] : by_position) all_points += counts.second;
  for (const auto& [position, counts] : by_position)
    if (static_cast<double>(counts.second) < 0.01 * static_cast<double>(all_points) / static_cast<double>(by_position.size()))
      throw InputError("projector position " + std::to_string(position) + ": its rays met a camera's at " + std::to_string(counts.second) + " points (" +
                       std::to_string(counts.first) + " pixels decoded" +
                       (counts.first ? "; is its pose in the manifest where it stood?)" : "; did it light the object where a camera looked?)"));
  // A turntable without markers in view: its axis and angles from the steps' clouds (ICP).
  if (align) {
    std::vector<std::uint32_t> step_of_view;
    std::vector<Eigen::Vector3d> eye_of_view;
    for (const auto& v : cloud.views) step_of_view.push_back(v.step), eye_of_view.push_back(capture_item(capture.cameras, v.camera, "camera").pose.translation);
    TurntableAlignmentOptions t;
    if (capture.holder_mm > 0) t.support_clearance_mm = support_clearance;
    r.turntable = align_turntable(capture, r.cloud.points, step_of_view, eye_of_view, t);
    capture.turntable_axis = r.turntable->axis, capture.turntable_deg = r.turntable->angles_deg;
    for (CaptureCamera& c : capture.cameras) c.pose.translation += r.turntable->shift;
    if (capture.projector) {
      capture.projector->pose.translation += r.turntable->shift;
      for (Pose& p : capture.projector->positions) p.translation += r.turntable->shift;
    }
    std::ostringstream clearance;
    clearance << support_clearance;
    if (cloud.points.size() < 3)
      throw InputError("every point lies on the turntable's top (within " + clearance.str() + " mm of it): is an object in the capture?");
  }
  // The cloud's noise across the surface averaged away, then normals toward the camera that saw
  // each point, smoothed within 0.5 mm.
  std::vector<Eigen::Vector3d> eyes;
  for (const auto& v : cloud.views) eyes.push_back(step_frame(capture, v.step).point(capture_item(capture.cameras, v.camera, "camera").pose.translation));
  if (o.smooth_mm > 0) project_onto_local_planes(r.cloud.points, eyes, o.smooth_mm);
  r.normals = cloud_normals(cloud.points, eyes);
  if (!o.mesh) return r;
  using Clock = std::chrono::steady_clock;
  report("mesh", 0);
  const auto start = Clock::now();
  r.mesh = poisson_mesh(cloud.points, r.normals, o.poisson);
  tangents_around_axis(r.mesh->mesh);  // the object stands on z = 0: around its vertical
  const auto meshed = Clock::now();
  report("atlas", 0);
  AtlasOptions a = o.atlas;
  if (!(a.pitch_mm > 0)) a.pitch_mm = camera_sampling_mm(capture, cloud);
  r.atlas = build_atlas(r.mesh->mesh, a);
  r.mesh_seconds = std::chrono::duration<double>(meshed - start).count(), r.atlas_seconds = std::chrono::duration<double>(Clock::now() - meshed).count();
  return r;
}

}  // namespace spax
