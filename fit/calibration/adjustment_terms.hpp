// What every bundle adjustment of a device shares: the parameter blocks of one optic (a camera
// or the projector), its projection (the distorted pinhole of render/device/capture_geometry,
// templated for Ceres' automatic derivatives) and the priors that hold a pose or intrinsics near
// the nominal within the device's stated tolerance.
#pragma once
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <vector>

#include "render/device/capture.hpp"
#include "render/device/device_tolerance.hpp"

namespace spax {

// Intrinsics f, cx, cy, k1, k2; the rotation device ← optic as an angle-axis vector; the centre in
// the device frame (mm).
struct Optic {
  double intrinsics[5];
  double rotation[3];
  double centre[3];
};

Optic optic_of(double f, double cx, double cy, double k1, double k2, const Pose& pose);
Pose pose_of(const Optic& optic);

// Device point → pixel (pixel centres at +0.5); false behind the optic.
template <typename T>
bool project_point(const T* intrinsics, const T* rotation, const T* centre, const T* device, T* pixel) {
  const T inverse[3] = {-rotation[0], -rotation[1], -rotation[2]};
  const T d[3] = {device[0] - centre[0], device[1] - centre[1], device[2] - centre[2]};
  T c[3];
  ceres::AngleAxisRotatePoint(inverse, d, c);
  if (c[2] <= T(0)) return false;
  const T x = c[0] / c[2], y = c[1] / c[2], r2 = x * x + y * y;
  const T factor = T(1) + intrinsics[3] * r2 + intrinsics[4] * r2 * r2;
  pixel[0] = intrinsics[0] * x * factor + intrinsics[1];
  pixel[1] = intrinsics[0] * y * factor + intrinsics[2];
  return true;
}

// Holder point → device frame at a step: x = R(a, θ)(X − p) + p, a = (tx, ty, 1)/|·|, p = (px, py, 0)
// (axis = {tx, ty, px, py}: the turntable axis' tilt and where it crosses the holder plane). With
// −θ, device → holder.
template <typename T>
void holder_to_device(const T* axis, const T* angle, const T* holder, T* device) {
  const T norm = ceres::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + T(1));
  const T aa[3] = {axis[0] / norm * angle[0], axis[1] / norm * angle[0], angle[0] / norm};
  const T x[3] = {holder[0] - axis[2], holder[1] - axis[3], holder[2]};
  ceres::AngleAxisRotatePoint(aa, x, device);
  device[0] += axis[2], device[1] += axis[3];
}

// (value − nominal) / σ per parameter: the factory's tolerance as a weak prior.
struct IntrinsicsPrior {
  std::vector<double> nominal, sigma;
  template <typename T>
  bool operator()(const T* value, T* residual) const {
    for (std::size_t i = 0; i < nominal.size(); ++i) residual[i] = (value[i] - T(nominal[i])) / T(sigma[i]);
    return true;
  }
};

// The pose's distance from the nominal one: the centre's offset over σ_mm (3 residuals) and the
// angle-axis vector of R·R₀ᵀ over σ_rad (3).
struct PosePrior {
  double nominal_rotation[3], nominal_centre[3], sigma_mm, sigma_rad;
  template <typename T>
  bool operator()(const T* rotation, const T* centre, T* residual) const {
    T q[4], q0_inverse[4], d[4];
    ceres::AngleAxisToQuaternion(rotation, q);
    const T r0[3] = {T(-nominal_rotation[0]), T(-nominal_rotation[1]), T(-nominal_rotation[2])};
    ceres::AngleAxisToQuaternion(r0, q0_inverse);
    ceres::QuaternionProduct(q, q0_inverse, d);
    ceres::QuaternionToAngleAxis(d, residual + 3);
    for (int i = 0; i < 3; ++i) residual[i] = (centre[i] - T(nominal_centre[i])) / T(sigma_mm), residual[3 + i] /= T(sigma_rad);
    return true;
  }
};

// The device's tolerance as priors on one optic: its pose always (σ position_mm, rotation_deg),
// its intrinsics when `nominal_intrinsics` is given (f, cx, cy, k1, k2: σ f·intrinsics,
// width·intrinsics twice, distortion_sigma twice).
void add_tolerance_priors(ceres::Problem& problem, Optic& optic, const Pose& nominal_pose, const std::vector<double>& nominal_intrinsics, double width,
                          const DeviceTolerance& tolerance, double distortion_sigma);
void add_intrinsics_prior(ceres::Problem& problem, double* intrinsics, const std::vector<double>& nominal, double width, const DeviceTolerance& tolerance,
                          double distortion_sigma);

// The residuals of some blocks without their loss functions, and their root mean square.
std::vector<double> plain_residuals(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& blocks);
double residual_rms(ceres::Problem& problem, const std::vector<ceres::ResidualBlockId>& blocks);

}  // namespace spax
