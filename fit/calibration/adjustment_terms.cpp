#include "fit/calibration/adjustment_terms.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace spax {

Optic optic_of(double f, double cx, double cy, double k1, double k2, const Pose& pose) {
  Optic o{{f, cx, cy, k1, k2}, {}, {pose.translation.x(), pose.translation.y(), pose.translation.z()}};
  const Eigen::AngleAxisd aa(pose.rotation);
  const Eigen::Vector3d v = aa.angle() * aa.axis();
  std::copy(v.data(), v.data() + 3, o.rotation);
  return o;
}

Pose pose_of(const Optic& o) {
  Pose p;
  const Eigen::Vector3d v(o.rotation[0], o.rotation[1], o.rotation[2]);
  p.rotation = v.norm() > 0 ? Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
  p.translation = Eigen::Vector3d(o.centre[0], o.centre[1], o.centre[2]);
  return p;
}

void add_intrinsics_prior(ceres::Problem& problem, double* intrinsics, const std::vector<double>& nominal, double width, const DeviceTolerance& t,
                          double distortion_sigma) {
  const std::vector<double> sigma = {t.intrinsics * nominal[0], t.intrinsics * width, t.intrinsics * width, distortion_sigma, distortion_sigma};
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<IntrinsicsPrior, 5, 5>(new IntrinsicsPrior{nominal, sigma}), nullptr, intrinsics);
}

void add_tolerance_priors(ceres::Problem& problem, Optic& optic, const Pose& nominal_pose, const std::vector<double>& nominal_intrinsics, double width,
                          const DeviceTolerance& t, double distortion_sigma) {
  if (!nominal_intrinsics.empty()) add_intrinsics_prior(problem, optic.intrinsics, nominal_intrinsics, width, t, distortion_sigma);
  const Optic at = optic_of(0, 0, 0, 0, 0, nominal_pose);
  auto* prior = new PosePrior{{at.rotation[0], at.rotation[1], at.rotation[2]}, {at.centre[0], at.centre[1], at.centre[2]}, t.position_mm, t.rotation_deg * M_PI / 180};
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PosePrior, 6, 3, 3>(prior), nullptr, optic.rotation, optic.centre);
}

std::vector<double> plain_residuals(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& blocks) {
  std::vector<double> r;
  if (blocks.empty()) return r;
  ceres::Problem::EvaluateOptions eo;
  eo.residual_blocks = blocks;
  eo.apply_loss_function = false;
  problem.Evaluate(eo, nullptr, &r, nullptr, nullptr);
  return r;
}

double residual_rms(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& blocks) {
  const std::vector<double> r = plain_residuals(problem, blocks);
  if (r.empty()) return 0;
  double sum = 0;
  for (double x : r) sum += x * x;
  return std::sqrt(sum / static_cast<double>(r.size()));
}

}  // namespace spax
