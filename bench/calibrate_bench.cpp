// Camera calibration from marker corners: Ceres against OpenCV's calibrateCamera on the same
// corners and the same model (per camera f with unit aspect, principal point, k1, k2; a free pose
// per view; reprojection error in px, no robust loss), one thread each. The corners are the
// holder markers of builtin:tac7 (markers on, 200 mm holder) projected through a device built to
// 2 mm and 1° (spax simulate --device-tolerance 2,1), with Gaussian noise of 0.1 px, the
// detection's error with sensor noise; both start from the nominal intrinsics. It also shows why
// spax calibrate needs its priors: a plane seen at one tilt (the turntable only turns it about its
// normal) pins neither solver's focal length, which both take to the same wrong value.
// Usage: spax-bench calibrate [SIZE] [STEPS] (default 256² cameras, 8 turntable steps).
#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <opencv2/calib3d.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "bench/bench.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/device/device_tolerance.hpp"
#include "render/device/holder_markers.hpp"
#include "render/device/tac7.hpp"

namespace spax::bench {
namespace {

// OpenCV's model: x = R·X + t, then x' = x/z · (1 + k1 r² + k2 r⁴), pixel = f·x' + c.
struct CornerError {
  double object[3], pixel[2];
  template <typename T>
  bool operator()(const T* intrinsics, const T* rvec, const T* tvec, T* residual) const {
    const T x[3] = {T(object[0]), T(object[1]), T(object[2])};
    T p[3];
    ceres::AngleAxisRotatePoint(rvec, x, p);
    for (int i = 0; i < 3; ++i) p[i] += tvec[i];
    const T u = p[0] / p[2], v = p[1] / p[2], r2 = u * u + v * v, d = T(1) + intrinsics[3] * r2 + intrinsics[4] * r2 * r2;
    residual[0] = intrinsics[0] * u * d + intrinsics[1] - T(pixel[0]);
    residual[1] = intrinsics[0] * v * d + intrinsics[2] - T(pixel[1]);
    return true;
  }
};

struct CameraViews {
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
};

struct Result {
  double seconds = 1e30, rms_px = 0;
  double intrinsics[5] = {};
};

double rms_of(const CameraViews& views, const double* k, const std::vector<std::array<double, 6>>& poses) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < views.object.size(); ++v)
    for (std::size_t i = 0; i < views.object[v].size(); ++i) {
      const CornerError e{{views.object[v][i].x, views.object[v][i].y, views.object[v][i].z}, {views.image[v][i].x, views.image[v][i].y}};
      double r[2];
      e(k, poses[v].data(), poses[v].data() + 3, r);
      sum += r[0] * r[0] + r[1] * r[1], n += 2;
    }
  return std::sqrt(sum / static_cast<double>(n));
}

Result run_opencv(const CameraViews& views, const CaptureCamera& nominal) {
  Result r;
  const cv::Size size(static_cast<int>(nominal.width), static_cast<int>(nominal.height));
  const int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_ASPECT_RATIO | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-12);
  for (int rep = 0; rep < 5; ++rep) {
    cv::Mat k = (cv::Mat_<double>(3, 3) << nominal.focal_px, 0, nominal.cx, 0, nominal.focal_px, nominal.cy, 0, 0, 1);
    cv::Mat dist = cv::Mat::zeros(5, 1, CV_64F);
    std::vector<cv::Mat> rvecs, tvecs;
    Stopwatch w;
    cv::calibrateCamera(views.object, views.image, size, k, dist, rvecs, tvecs, flags, stop);
    r.seconds = std::min(r.seconds, w.seconds());
    r.intrinsics[0] = k.at<double>(0, 0), r.intrinsics[1] = k.at<double>(0, 2), r.intrinsics[2] = k.at<double>(1, 2);
    r.intrinsics[3] = dist.at<double>(0), r.intrinsics[4] = dist.at<double>(1);
    // Its returned RMS is per corner (√2 × per coordinate): measured here as for Ceres instead.
    std::vector<std::array<double, 6>> poses(rvecs.size());
    for (std::size_t v = 0; v < poses.size(); ++v)
      for (int i = 0; i < 3; ++i) poses[v][i] = rvecs[v].at<double>(i), poses[v][3 + i] = tvecs[v].at<double>(i);
    r.rms_px = rms_of(views, r.intrinsics, poses);
  }
  return r;
}

Result run_ceres(const CameraViews& views, const CaptureCamera& nominal) {
  Result r;
  for (int rep = 0; rep < 5; ++rep) {
    Stopwatch w;
    double k[5] = {nominal.focal_px, nominal.cx, nominal.cy, 0, 0};
    const cv::Matx33d kc(k[0], 0, k[1], 0, k[0], k[2], 0, 0, 1);
    std::vector<std::array<double, 6>> poses(views.object.size());
    ceres::Problem problem;
    for (std::size_t v = 0; v < views.object.size(); ++v) {
      cv::Mat rvec, tvec;  // the same start OpenCV makes for itself: PnP under the guessed intrinsics
      cv::solvePnP(views.object[v], views.image[v], kc, cv::noArray(), rvec, tvec);
      for (int i = 0; i < 3; ++i) poses[v][i] = rvec.at<double>(i), poses[v][3 + i] = tvec.at<double>(i);
      for (std::size_t i = 0; i < views.object[v].size(); ++i) {
        const cv::Point3f& o = views.object[v][i];
        const cv::Point2f& p = views.image[v][i];
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CornerError, 2, 5, 3, 3>(new CornerError{{o.x, o.y, o.z}, {p.x, p.y}}), nullptr, k,
                                 poses[v].data(), poses[v].data() + 3);
      }
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_SCHUR;
    so.num_threads = 1;
    so.max_num_iterations = 200;
    so.function_tolerance = 1e-12, so.parameter_tolerance = 1e-12, so.gradient_tolerance = 1e-12;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    r.seconds = std::min(r.seconds, w.seconds());
    std::copy(k, k + 5, r.intrinsics);
    r.rms_px = rms_of(views, k, poses);
  }
  return r;
}

}  // namespace

int calibrate(int argc, char** argv) {
  Tac7Options o;
  o.resolution = argc > 1 ? static_cast<std::uint32_t>(std::stoul(argv[1])) : 256;
  o.turntable_steps = argc > 2 ? static_cast<std::uint32_t>(std::stoul(argv[2])) : 8;
  o.markers = true, o.holder_mm = 200;
  const Capture nominal = tac7_capture_plan(o);
  DeviceTolerance tolerance;
  tolerance.position_mm = 2, tolerance.rotation_deg = 1;
  const Capture truth = perturbed_device(nominal, tolerance, 1);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.1);

  double opencv_s = 0, ceres_s = 0, worst_rms_gap = 0, worst_focal_gap = 0;
  std::size_t corners = 0;
  std::printf("spax-bench calibrate: %u² cameras, %u turntable steps, %zu markers, corner noise 0.1 px, one thread\n", o.resolution, o.turntable_steps,
              nominal.markers.size());
  for (std::size_t c = 0; c < truth.cameras.size(); ++c) {
    const CaptureCamera& cam = truth.cameras[c];
    CameraViews views;
    for (std::uint32_t s = 0; s < truth.turntable_deg.size(); ++s) {
      const StepFrame step = step_frame(truth, s);
      std::vector<cv::Point3f> object;
      std::vector<cv::Point2f> image;
      for (const CaptureMarker& m : truth.markers)
        for (const Eigen::Vector3d& corner : marker_corners(m)) {
          const auto p = project_to_camera(cam, corner, step);
          if (!p || p->x() < 0 || p->y() < 0 || p->x() > cam.width || p->y() > cam.height) continue;
          object.emplace_back(static_cast<float>(corner.x()), static_cast<float>(corner.y()), static_cast<float>(corner.z()));
          // OpenCV's pixel centres are at integers, spax's at halves.
          image.emplace_back(static_cast<float>(p->x() - 0.5 + noise(rng)), static_cast<float>(p->y() - 0.5 + noise(rng)));
        }
      if (object.size() >= 8) views.object.push_back(std::move(object)), views.image.push_back(std::move(image));
    }
    CaptureCamera guess = nominal.cameras[c];
    guess.cx -= 0.5, guess.cy -= 0.5;
    const Result cv_result = run_opencv(views, guess), ceres_result = run_ceres(views, guess);
    std::size_t n = 0;
    for (const auto& v : views.object) n += v.size();
    corners += n;
    opencv_s += cv_result.seconds, ceres_s += ceres_result.seconds;
    worst_rms_gap = std::max(worst_rms_gap, std::abs(cv_result.rms_px - ceres_result.rms_px));
    worst_focal_gap = std::max(worst_focal_gap, std::abs(cv_result.intrinsics[0] / ceres_result.intrinsics[0] - 1));
    std::printf("  %s: %zu views, %zu corners; OpenCV %.2f ms, RMS %.4f px, f %.3f; Ceres %.2f ms, RMS %.4f px, f %.3f (true %.3f, nominal %.3f)\n", cam.id.c_str(),
                views.object.size(), n, 1e3 * cv_result.seconds, cv_result.rms_px, cv_result.intrinsics[0], 1e3 * ceres_result.seconds, ceres_result.rms_px,
                ceres_result.intrinsics[0], cam.focal_px, nominal.cameras[c].focal_px);
  }
  std::printf("  all cameras: OpenCV calibrateCamera %.2f ms, Ceres %.2f ms (Ceres/OpenCV time %.2f); RMS differs by at most %.2g px, f by %.2g\n",
              1e3 * opencv_s, 1e3 * ceres_s, ceres_s / opencv_s, worst_rms_gap, worst_focal_gap);
  std::printf("{\"bench\":\"calibrate\",\"resolution\":%u,\"steps\":%u,\"corners\":%zu,\"opencv_s\":%.6g,\"ceres_s\":%.6g,\"ratio\":%.4g,\"rms_gap_px\":%.3g,\"focal_gap\":%.3g}\n",
              o.resolution, o.turntable_steps, corners, opencv_s, ceres_s, ceres_s / opencv_s, worst_rms_gap, worst_focal_gap);
  return 0;
}

}  // namespace spax::bench
