#include "fit/calibration/turntable_alignment.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "fit/calibration/adjustment_terms.hpp"
#include "fit/geometry/point_grid.hpp"
#include "fit/geometry/point_normals.hpp"
#include "fit/geometry/support_plane.hpp"
#include "render/device/capture_geometry.hpp"

namespace spax {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Device → holder at angle θ: the holder turned back by −θ about the axis.
template <typename T>
void device_to_holder(const T* axis, const T* angle, const T* device, T* holder) {
  const T back = -angle[0];
  holder_to_device(axis, &back, device, holder);
}

// Point a of one step against the plane of point b (normal n) of another, both in the device
// frame at their own steps, compared in the holder frame.
struct StepPairError {
  Eigen::Vector3d a, b, n;
  double sigma = 1;  // the pairs' noise (mm): residuals in its units, so the priors weigh as they should
  template <typename T>
  bool operator()(const T* axis, const T* angle_a, const T* angle_b, T* residual) const {
    const T xa[3] = {T(a.x()), T(a.y()), T(a.z())}, xb[3] = {T(b.x()), T(b.y()), T(b.z())};
    const T xn[3] = {T(b.x() + n.x()), T(b.y() + n.y()), T(b.z() + n.z())};
    T ha[3], hb[3], hn[3];
    device_to_holder(axis, angle_a, xa, ha);
    device_to_holder(axis, angle_b, xb, hb);
    device_to_holder(axis, angle_b, xn, hn);  // the plane's normal turned with it (the map is rigid)
    residual[0] = ((hn[0] - hb[0]) * (ha[0] - hb[0]) + (hn[1] - hb[1]) * (ha[1] - hb[1]) + (hn[2] - hb[2]) * (ha[2] - hb[2])) / T(sigma);
    return true;
  }
};

struct TurntablePrior {
  double nominal[4], sigma_tilt, sigma_mm;
  template <typename T>
  bool operator()(const T* axis, T* residual) const {
    for (int i = 0; i < 2; ++i) residual[i] = (axis[i] - T(nominal[i])) / T(sigma_tilt), residual[2 + i] = (axis[2 + i] - T(nominal[2 + i])) / T(sigma_mm);
    return true;
  }
};

struct AnglePrior {
  double nominal, sigma;
  template <typename T>
  bool operator()(const T* angle, T* residual) const {
    residual[0] = (angle[0] - T(nominal)) / T(sigma);
    return true;
  }
};

struct Pair {
  std::uint32_t a, b;
};

// The holder plane put on the support in the cloud, and the support's points dropped.
void drop_support(std::vector<SurfacePoint>& points, const TurntableAlignmentOptions& o, TurntableAlignment& out) {
  if (!(o.support_clearance_mm > 0)) return;
  // Moving the device frame along the axis moves the holder frame with it and leaves the
  // turntable's motion as it is (R(a, θ) t = t for t along a).
  const SupportPlane top = find_support_plane(points);
  if (top.points == 0) return;
  out.shift = -top.height / out.axis.direction.z() * out.axis.direction;
  const std::size_t before = points.size();
  // Below the clearance over the top as fitted (what is left of its tilt included): the support.
  std::erase_if(points, [&](const SurfacePoint& p) { return top.above(p.position) < o.support_clearance_mm; });
  for (SurfacePoint& p : points) p.position += out.shift;
  out.support_points = before - points.size();
}


}  // namespace

TurntableAlignment align_turntable(const Capture& capture, std::vector<SurfacePoint>& points, const std::vector<std::uint32_t>& step_of_view,
                                   const std::vector<Eigen::Vector3d>& eye_of_view, const TurntableAlignmentOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TurntableAlignment out;
  out.axis = capture.turntable_axis;
  out.angles_deg = capture.turntable_deg;
  std::vector<std::uint32_t> step(points.size());
  std::set<std::uint32_t> steps;
  for (std::size_t i = 0; i < points.size(); ++i) steps.insert(step[i] = step_of_view.at(points[i].view));
  if (steps.size() < 2) {
    drop_support(points, o, out);
    return out;
  }

  // Every point in the device frame at its step, its normal from its own step's cloud.
  std::vector<Eigen::Vector3d> device(points.size()), normal(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) device[i] = step_frame(capture, step[i]).device_point(points[i].position);
  for (std::uint32_t s : steps) {
    std::vector<SurfacePoint> own;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (step[i] == s) own.push_back({device[i], points[i].gap_mm, points[i].view}), index.push_back(i);
    const std::vector<Eigen::Vector3f> n = cloud_normals(own, eye_of_view);
    for (std::size_t k = 0; k < index.size(); ++k) normal[index[k]] = n[k].cast<double>();
  }

  // The turntable's parameters as device_calibration holds them: tilt, crossing, angles (rad).
  const TurntableAxis& a0 = capture.turntable_axis;
  const Eigen::Vector3d crossing = a0.point - a0.point.z() / a0.direction.z() * a0.direction;
  double axis[4] = {a0.direction.x() / a0.direction.z(), a0.direction.y() / a0.direction.z(), crossing.x(), crossing.y()};
  const double nominal_axis[4] = {axis[0], axis[1], axis[2], axis[3]};
  std::vector<double> angles(capture.turntable_deg.size());
  for (std::size_t s = 0; s < angles.size(); ++s) angles[s] = capture.turntable_deg[s] * kDeg;
  const std::vector<double> nominal_angles = angles;
  const std::uint32_t first = *steps.begin();

  auto holder_points = [&]() {
    std::vector<Eigen::Vector3d> h(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) device_to_holder(axis, &angles[step[i]], device[i].data(), h[i].data());
    return h;
  };
  // Each sampled point's nearest point of another step within `radius`, in the holder frame.
  auto find_pairs = [&](const std::vector<Eigen::Vector3d>& h, double radius) {
    const PointGrid grid(h, radius);
    const std::size_t stride = std::max<std::size_t>(1, points.size() / std::max<std::size_t>(o.pairs, 1));
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < points.size(); i += stride) {
      double best = radius * radius;
      std::uint32_t found = UINT32_MAX;
      grid.within(h[i], radius, [&](std::uint32_t j) {
        if (step[j] == step[i]) return;
        const double d = (h[j] - h[i]).squaredNorm();
        if (d < best) best = d, found = j;
      });
      if (found != UINT32_MAX) pairs.push_back({static_cast<std::uint32_t>(i), found});
    }
    return pairs;
  };
  // The steps' misfit under the current turntable: the mean point-to-plane distance over its own
  // pairs within the first round's radius (a mean of magnitudes: pairs a wrong turntable puts
  // millimetres apart count, a few far ones do not rule it).
  auto misfit = [&](std::size_t& count) {
    const std::vector<Eigen::Vector3d> h = holder_points();
    const std::vector<Pair> pairs = find_pairs(h, o.start_mm);
    double sum = 0;
    for (const Pair& p : pairs) {
      double r;
      StepPairError{device[p.a], device[p.b], normal[p.b]}(axis, &angles[step[p.a]], &angles[step[p.b]], &r);
      sum += std::abs(r);
    }
    count = pairs.size();
    return pairs.empty() ? 0.0 : sum / static_cast<double>(pairs.size());
  };
  std::size_t nominal_pairs = 0;
  out.misfit_nominal_mm = misfit(nominal_pairs);

  const DeviceTolerance& tol = o.tolerance;
  for (int round = 0; round < o.rounds; ++round) {
    const double t = o.rounds > 1 ? static_cast<double>(round) / (o.rounds - 1) : 1.0;
    const double radius = o.start_mm * std::pow(o.end_mm / o.start_mm, t);
    const std::vector<Pair> pairs = find_pairs(holder_points(), radius);
    if (pairs.size() < 10) break;
    // The pairs' noise from their own spread (σ = 1.2533 · mean |r| for a normal distribution),
    // no finer than a micrometre.
    double spread = 0;
    for (const Pair& p : pairs) {
      double r;
      StepPairError{device[p.a], device[p.b], normal[p.b]}(axis, &angles[step[p.a]], &angles[step[p.b]], &r);
      spread += std::abs(r);
    }
    const double sigma = std::max(1e-3, 1.2533 * spread / static_cast<double>(pairs.size()));
    ceres::Problem problem;
    for (const Pair& p : pairs)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<StepPairError, 1, 4, 1, 1>(new StepPairError{device[p.a], device[p.b], normal[p.b], sigma}),
                               new ceres::HuberLoss(2.0), axis, &angles[step[p.a]], &angles[step[p.b]]);
    auto* prior = new TurntablePrior{{nominal_axis[0], nominal_axis[1], nominal_axis[2], nominal_axis[3]}, std::tan(tol.rotation_deg * kDeg), tol.position_mm};
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TurntablePrior, 4, 4>(prior), nullptr, axis);
    for (std::uint32_t s : steps) {
      if (!problem.HasParameterBlock(&angles[s])) continue;
      if (s == first) problem.SetParameterBlockConstant(&angles[s]);
      else
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AnglePrior, 1, 1>(new AnglePrior{nominal_angles[s], tol.angle_fraction * tol.rotation_deg * kDeg}),
                                 nullptr, &angles[s]);
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = 50;
    so.num_threads = 1;  // one order of sums: the same turntable on every machine
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
  }
  out.misfit_mm = misfit(out.pairs);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Kept unless the steps fit each other clearly better.
  if (out.misfit_nominal_mm > o.keep_nominal_ratio * out.misfit_mm) {
    out.kept_nominal = false;
    out.axis.direction = Eigen::Vector3d(axis[0], axis[1], 1).normalized();
    out.axis.point = Eigen::Vector3d(axis[2], axis[3], 0);
    for (std::size_t s = 0; s < angles.size(); ++s) out.angles_deg[s] = angles[s] / kDeg;
    for (std::size_t i = 0; i < points.size(); ++i) device_to_holder(axis, &angles[step[i]], device[i].data(), points[i].position.data());
  }
  drop_support(points, o, out);
  return out;
}

}  // namespace spax
