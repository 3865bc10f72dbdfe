#include "fit/calibration/device_calibration.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <opencv2/calib3d.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

#include "fit/calibration/adjustment_terms.hpp"
#include "fit/geometry/geometry_pipeline.hpp"
#include "fit/calibration/marker_detection.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/device/holder_markers.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct MarkerCornerError {
  Eigen::Vector3d holder;
  Eigen::Vector2d pixel;
  template <typename T>
  bool operator()(const T* intrinsics, const T* rotation, const T* centre, const T* axis, const T* angle, T* residual) const {
    const T x[3] = {T(holder.x()), T(holder.y()), T(holder.z())};
    T device[3], p[2];
    holder_to_device(axis, angle, x, device);
    if (!project_point(intrinsics, rotation, centre, device, p)) return false;
    residual[0] = p[0] - pixel.x(), residual[1] = p[1] - pixel.y();
    return true;
  }
};

// A camera pixel that saw projector pixel (column, row): the projector pixel's centre lies on
// the image of the camera pixel's ray in the projector (its epipolar line). The residual is the
// distance from that line in projector pixels; depth along the ray is free, so no point is needed.
struct EpipolarError {
  Eigen::Vector2d camera_pixel, projector_pixel;
  template <typename T>
  bool operator()(const T* ci, const T* cr, const T* cc, const T* pi, const T* pr, const T* pc, T* residual) const {
    const T xd = (T(camera_pixel.x()) - ci[1]) / ci[0], yd = (T(camera_pixel.y()) - ci[2]) / ci[0];
    T x = xd, y = yd;
    for (int i = 0; i < 12; ++i) {  // undistort: the fixed point of render/device/capture_geometry's undistort
      const T r2 = x * x + y * y, factor = T(1) + ci[3] * r2 + ci[4] * r2 * r2;
      x = xd / factor, y = yd / factor;
    }
    const T ray[3] = {x, y, T(1)};
    T direction[3];
    ceres::AngleAxisRotatePoint(cr, ray, direction);
    const T inverse[3] = {-pr[0], -pr[1], -pr[2]};
    const T offset[3] = {cc[0] - pc[0], cc[1] - pc[1], cc[2] - pc[2]};
    T origin_p[3], direction_p[3];
    ceres::AngleAxisRotatePoint(inverse, offset, origin_p);
    ceres::AngleAxisRotatePoint(inverse, direction, direction_p);
    // Homogeneous images of the ray's origin and its vanishing point; the line through both.
    const T a[3] = {pi[0] * origin_p[0] + pi[1] * origin_p[2], pi[0] * origin_p[1] + pi[2] * origin_p[2], origin_p[2]};
    const T b[3] = {pi[0] * direction_p[0] + pi[1] * direction_p[2], pi[0] * direction_p[1] + pi[2] * direction_p[2], direction_p[2]};
    const T l[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    const T norm = ceres::sqrt(l[0] * l[0] + l[1] * l[1]);
    if (norm <= T(0)) return false;
    residual[0] = (l[0] * T(projector_pixel.x()) + l[1] * T(projector_pixel.y()) + l[2]) / norm;
    return true;
  }
};

double rotation_deg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg; }

std::string view_name(const std::string& camera, std::uint32_t step) { return "camera " + camera + ", turntable step " + std::to_string(step); }

double seconds_since(std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); }

}  // namespace

double DeviceDifference::camera_position_mm_max() const {
  double m = 0;
  for (const PoseChange& c : cameras) m = std::max(m, c.position_mm);
  return m;
}
double DeviceDifference::camera_rotation_deg_max() const {
  double m = 0;
  for (const PoseChange& c : cameras) m = std::max(m, c.rotation_deg);
  return m;
}
double DeviceDifference::focal_rel_max() const {
  double m = std::abs(projector.focal_rel);
  for (const PoseChange& c : cameras) m = std::max(m, std::abs(c.focal_rel));
  return m;
}

double DeviceDifference::projector_position_mm_max() const {
  double m = projector.position_mm;
  for (const PoseChange& c : projector_positions) m = std::max(m, c.position_mm);
  return m;
}
double DeviceDifference::projector_rotation_deg_max() const {
  double m = projector.rotation_deg;
  for (const PoseChange& c : projector_positions) m = std::max(m, c.rotation_deg);
  return m;
}

DeviceDifference device_difference(const Capture& from, const Capture& to) {
  if (from.cameras.size() != to.cameras.size() || from.turntable_deg.size() != to.turntable_deg.size() || from.projector.has_value() != to.projector.has_value())
    throw InputError("device comparison: the two devices differ in cameras, turntable steps or projector");
  auto change = [](const std::string& id, const Pose& a, const Pose& b, double fa, double fb, double cxa, double cxb, double cya, double cyb) {
    return PoseChange{id, (b.translation - a.translation).norm(), rotation_deg(a.rotation, b.rotation), fb / fa - 1, cxb - cxa, cyb - cya};
  };
  DeviceDifference d;
  for (const CaptureCamera& a : from.cameras) {
    const CaptureCamera& b = capture_item(to.cameras, a.id, "camera");
    d.cameras.push_back(change(a.id, a.pose, b.pose, a.focal_px, b.focal_px, a.cx, b.cx, a.cy, b.cy));
  }
  if (from.projector) {
    const CaptureProjector &a = *from.projector, &b = *to.projector;
    d.projector = change("projector", a.pose, b.pose, a.focal_px, b.focal_px, a.cx, b.cx, a.cy, b.cy);
    if (a.positions.size() != b.positions.size()) throw InputError("device comparison: the two projectors stand at different numbers of positions");
    for (std::size_t k = 0; k < a.positions.size(); ++k)
      d.projector_positions.push_back(change("projector position " + std::to_string(k + 1), a.positions[k], b.positions[k], a.focal_px, b.focal_px, a.cx, b.cx, a.cy, b.cy));
  }
  d.axis_tilt_deg = std::acos(std::clamp(from.turntable_axis.direction.normalized().dot(to.turntable_axis.direction.normalized()), -1.0, 1.0)) / kDeg;
  // The axes' offset where they cross the holder plane.
  auto crossing = [](const TurntableAxis& a) -> Eigen::Vector3d { return a.point - a.point.z() / a.direction.z() * a.direction; };
  d.axis_offset_mm = (crossing(from.turntable_axis) - crossing(to.turntable_axis)).norm();
  for (std::size_t s = 0; s < from.turntable_deg.size(); ++s) d.angle_max_deg = std::max(d.angle_max_deg, std::abs(to.turntable_deg[s] - from.turntable_deg[s]));
  return d;
}

DeviceCalibration calibrate_device(const Capture& nominal, const FrameReader& read, const DeviceCalibrationOptions& o) {
  if (nominal.markers.empty()) throw InputError("calibrate: the capture's manifest names no holder markers (<markers>), so there is nothing to calibrate against");
  for (const std::string& problem : marker_layout_problems(nominal)) throw InputError("calibrate: " + problem);
  if (!(o.tolerance.position_mm > 0 && o.tolerance.rotation_deg > 0 && o.tolerance.intrinsics > 0))
    throw InputError("calibrate: the device's tolerance must be above 0 in every part (it is the priors' σ)");
  auto report = [&](double f) {
    if (o.progress) o.progress(f);
  };
  DeviceCalibration out;
  const auto t0 = std::chrono::steady_clock::now();

  // 1. Markers in every view.
  std::map<int, const CaptureMarker*> marker_by_id;
  std::vector<int> ids;
  for (const CaptureMarker& m : nominal.markers) marker_by_id[m.id] = &m, ids.push_back(m.id);
  std::set<std::pair<std::string, std::uint32_t>> view_set;
  for (const CaptureFrame& f : nominal.frames)
    if (!f.dark) view_set.insert({f.camera, f.step});
  struct Seen {
    std::string camera;
    std::uint32_t step;
    std::vector<DetectedMarker> markers;
  };
  std::vector<Seen> seen;
  for (const auto& [camera, step] : view_set) {
    const CaptureCamera& cam = capture_item(nominal.cameras, camera, "camera");
    const std::vector<float> image = marker_image(nominal, read, camera, step);
    seen.push_back({camera, step, detect_markers(image, cam.width, cam.height, nominal.marker_dictionary, ids)});
    report(0.4 * static_cast<double>(seen.size()) / static_cast<double>(view_set.size()));
  }

  // 2. A first pose per camera: PnP on the step where it sees the most markers, moved into the
  // device frame with the nominal turntable.
  std::map<std::string, Optic> optics;
  for (const CaptureCamera& cam : nominal.cameras) {
    const Seen* best = nullptr;
    for (const Seen& s : seen)
      if (s.camera == cam.id && (!best || s.markers.size() > best->markers.size())) best = &s;
    if (!best || best->markers.size() < o.min_markers) {
      std::string counts;
      for (const Seen& s : seen)
        if (s.camera == cam.id) counts += (counts.empty() ? "" : ", ") + std::string("step ") + std::to_string(s.step) + ": " + std::to_string(s.markers.size());
      throw InputError("calibrate: camera " + cam.id + " sees at most " + std::to_string(best ? best->markers.size() : 0) + " of the " +
                       std::to_string(nominal.markers.size()) + " " + nominal.marker_dictionary + " markers (" + counts + "); it needs " +
                       std::to_string(o.min_markers) + " in one step");
    }
    std::vector<cv::Point3d> object;
    std::vector<cv::Point2d> image;
    for (const DetectedMarker& m : best->markers) {
      const auto corners = marker_corners(*marker_by_id.at(m.id));
      for (int j = 0; j < 4; ++j) object.emplace_back(corners[j].x(), corners[j].y(), corners[j].z()), image.emplace_back(m.corners[j].x() - 0.5, m.corners[j].y() - 0.5);
    }
    const cv::Matx33d k(cam.focal_px, 0, cam.cx - 0.5, 0, cam.focal_px, cam.cy - 0.5, 0, 0, 1);
    const std::vector<double> distortion = {cam.k1, cam.k2, 0, 0};
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(object, image, k, distortion, rvec, tvec, false, cv::SOLVEPNP_ITERATIVE))
      throw InputError("calibrate: " + view_name(cam.id, best->step) + ": no camera pose fits its markers (PnP failed)");
    cv::Matx33d r;
    cv::Rodrigues(rvec, r);
    Eigen::Matrix3d camera_from_holder;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) camera_from_holder(i, j) = r(i, j);
    const Eigen::Vector3d t(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
    // Holder at this step → device (nominal turntable), then the camera's pose in the device.
    const StepFrame step = step_frame(nominal, best->step);
    Pose pose;
    pose.rotation = step.rotation.transpose() * camera_from_holder.transpose();
    pose.translation = step.device_point(-camera_from_holder.transpose() * t);
    const double moved = (pose.translation - cam.pose.translation).norm(), turned = rotation_deg(pose.rotation, cam.pose.rotation);
    if (moved > o.max_change_mm || turned > o.max_change_deg)
      throw InputError("calibrate: " + view_name(cam.id, best->step) + ": its markers put the camera " + format_number(moved) + " mm and " +
                       format_number(turned) + "° from the manifest's pose (at most " + format_number(o.max_change_mm) + " mm and " +
                       format_number(o.max_change_deg) + "° can be recovered): is this manifest this device's, and are the markers where it says?");
    optics[cam.id] = optic_of(cam.focal_px, cam.cx, cam.cy, cam.k1, cam.k2, pose);
  }

  // 3. The adjustment.
  std::vector<double> angles(nominal.turntable_deg.size());
  for (std::size_t s = 0; s < angles.size(); ++s) angles[s] = nominal.turntable_deg[s] * kDeg;
  const TurntableAxis& a0 = nominal.turntable_axis;
  double axis[4] = {a0.direction.x() / a0.direction.z(), a0.direction.y() / a0.direction.z(), 0, 0};
  const Eigen::Vector3d crossing = a0.point - a0.point.z() / a0.direction.z() * a0.direction;
  axis[2] = crossing.x(), axis[3] = crossing.y();
  Optic projector{};
  if (nominal.projector) {
    const CaptureProjector& p = *nominal.projector;
    projector = optic_of(p.focal_px, p.cx, p.cy, 0, 0, p.pose);
  }

  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> marker_blocks, sl_blocks;
  std::vector<std::size_t> marker_view;  // which `seen` entry each marker residual came from
  for (std::size_t v = 0; v < seen.size(); ++v) {
    const Seen& s = seen[v];
    Optic& cam = optics.at(s.camera);
    for (const DetectedMarker& m : s.markers) {
      const auto corners = marker_corners(*marker_by_id.at(m.id));
      for (int j = 0; j < 4; ++j) {
        auto* cost = new ceres::AutoDiffCostFunction<MarkerCornerError, 2, 5, 3, 3, 4, 1>(new MarkerCornerError{corners[j], m.corners[j]});
        marker_blocks.push_back(problem.AddResidualBlock(cost, new ceres::HuberLoss(1.0), cam.intrinsics, cam.rotation, cam.centre, axis, &angles[s.step]));
        marker_view.push_back(v);
      }
    }
    out.views.push_back({s.camera, s.step, s.markers.size(), 0});
  }
  out.marker_corners = marker_blocks.size();
  // The device frame is the holder's at the first step's angle; with one angle, no axis shows.
  problem.SetParameterBlockConstant(&angles[0]);
  std::set<double> distinct(nominal.turntable_deg.begin(), nominal.turntable_deg.end());
  if (distinct.size() < 2) problem.SetParameterBlockConstant(axis);

  if (nominal.projector) {
    const GrayCodePatterns patterns(nominal.projector->width, nominal.projector->height);
    std::size_t done = 0;
    for (const auto& [camera, step] : view_set) {
      bool has_patterns = false;
      for (const CaptureFrame& f : nominal.frames) has_patterns |= f.camera == camera && f.step == step && f.pattern >= 0;
      if (!has_patterns) continue;
      const CaptureCamera& cam = capture_item(nominal.cameras, camera, "camera");
      const DecodedView d = decode_view(nominal, read, camera, step);
      const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(d.decoded) / o.correspondences_per_view))));
      Optic& c = optics.at(camera);
      for (std::uint32_t py = static_cast<std::uint32_t>(stride / 2); py < cam.height; py += static_cast<std::uint32_t>(stride))
        for (std::uint32_t px = static_cast<std::uint32_t>(stride / 2); px < cam.width; px += static_cast<std::uint32_t>(stride)) {
          const std::size_t i = std::size_t(py) * cam.width + px;
          if (d.state[i] != kDecoded) continue;
          auto* cost = new ceres::AutoDiffCostFunction<EpipolarError, 1, 5, 3, 3, 5, 3, 3>(
              new EpipolarError{{px + 0.5, py + 0.5}, {d.column[i] + 0.5, d.row[i] + 0.5}});
          sl_blocks.push_back(problem.AddResidualBlock(cost, new ceres::HuberLoss(1.0), c.intrinsics, c.rotation, c.centre, projector.intrinsics,
                                                       projector.rotation, projector.centre));
        }
      report(0.4 + 0.3 * static_cast<double>(++done) / static_cast<double>(view_set.size()));
    }
    // The projector has no distortion in the model: k1 and k2 stay 0.
    problem.SetManifold(projector.intrinsics, new ceres::SubsetManifold(5, {3, 4}));
  }
  out.correspondences = sl_blocks.size();

  // Priors: the factory's tolerance on every pose and on the intrinsics. The marker field is one
  // plane, so each camera keeps a near-degenerate family (focal length against distance, principal
  // point against lateral position) that the data cannot pin; without priors the noise walks the
  // solution along it, up to 6 mm from an exact nominal device.
  for (const CaptureCamera& cam : nominal.cameras)
    add_tolerance_priors(problem, optics.at(cam.id), cam.pose, {cam.focal_px, cam.cx, cam.cy, cam.k1, cam.k2}, cam.width, o.tolerance, o.distortion_prior);
  if (nominal.projector) {
    const CaptureProjector& p = *nominal.projector;
    add_tolerance_priors(problem, projector, p.pose, {p.focal_px, p.cx, p.cy, 0, 0}, p.width, o.tolerance, 1);
  }


  out.marker_rms_nominal_px = residual_rms(problem, marker_blocks);
  out.detection_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 200;
  so.function_tolerance = 1e-12, so.parameter_tolerance = 1e-12, so.gradient_tolerance = 1e-12;
  so.num_threads = 1;  // its sums in one order: the same device on every machine (MPI ranks each calibrate it)
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  out.iterations = static_cast<int>(summary.iterations.size());
  // Gray-code pairs more than 3 projector pixels off their line are decoding errors: drop, solve again.
  if (!sl_blocks.empty()) {
    const std::vector<double> r = plain_residuals(problem, sl_blocks);
    std::vector<ceres::ResidualBlockId> kept;
    for (std::size_t i = 0; i < sl_blocks.size(); ++i) {
      if (std::abs(r[i]) > 3) problem.RemoveResidualBlock(sl_blocks[i]);
      else kept.push_back(sl_blocks[i]);
    }
    out.correspondences_dropped = sl_blocks.size() - kept.size();
    sl_blocks = std::move(kept);
    if (out.correspondences_dropped > 0) {
      ceres::Solve(so, &problem, &summary);
      out.iterations += static_cast<int>(summary.iterations.size());
    }
  }
  out.adjustment_s = seconds_since(t1);
  report(1.0);
  if (summary.termination_type == ceres::FAILURE || !std::isfinite(summary.final_cost))
    throw InputError("calibrate: the bundle adjustment failed (" + summary.message + ")");
  out.marker_rms_px = residual_rms(problem, marker_blocks);
  out.structured_light_rms_px = residual_rms(problem, sl_blocks);
  {  // per view
    const std::vector<double> r = plain_residuals(problem, marker_blocks);
    std::vector<double> sum(seen.size(), 0.0);
    std::vector<std::size_t> count(seen.size(), 0);
    for (std::size_t i = 0; i < marker_blocks.size(); ++i) sum[marker_view[i]] += r[2 * i] * r[2 * i] + r[2 * i + 1] * r[2 * i + 1], ++count[marker_view[i]];
    for (std::size_t v = 0; v < seen.size(); ++v) out.views[v].marker_rms_px = count[v] ? std::sqrt(sum[v] / (2.0 * static_cast<double>(count[v]))) : 0;
  }
  // A corner more than 2 px off after the adjustment on average: the device is not this model.
  for (const DeviceCalibration::View& v : out.views)
    if (v.marker_rms_px > 2)
      throw InputError("calibrate: " + view_name(v.camera, v.step) + ": its markers stay " + format_number(v.marker_rms_px) +
                       " px RMS from where the adjusted device puts them (the adjustment did not converge to this device)");

  // 4. The calibrated device.
  out.capture = nominal;
  for (CaptureCamera& cam : out.capture.cameras) {
    const Optic& c = optics.at(cam.id);
    cam.focal_px = c.intrinsics[0], cam.cx = c.intrinsics[1], cam.cy = c.intrinsics[2], cam.k1 = c.intrinsics[3], cam.k2 = c.intrinsics[4];
    cam.pose = pose_of(c);
  }
  if (out.capture.projector) {
    CaptureProjector& p = *out.capture.projector;
    p.focal_px = projector.intrinsics[0], p.cx = projector.intrinsics[1], p.cy = projector.intrinsics[2];
    p.pose = pose_of(projector);
  }
  out.capture.turntable_axis.direction = Eigen::Vector3d(axis[0], axis[1], 1).normalized();
  out.capture.turntable_axis.point = Eigen::Vector3d(axis[2], axis[3], 0);
  for (std::size_t s = 0; s < angles.size(); ++s) out.capture.turntable_deg[s] = angles[s] / kDeg;
  out.change = device_difference(nominal, out.capture);
  return out;
}

}  // namespace spax
