// Where a capture's camera pixels look: rays through the distorted pinhole model, expressed in
// the sample's frame (the holder frame turned with the turntable), and the cameras' fall-off.
// Shared by the virtual scanner (forward) and the calibration and geometry stages (inverse).
#pragma once
#include <optional>

#include <Eigen/Core>

#include "render/device/capture.hpp"

namespace spax {

// A device point or direction (holder frame, fixed to the device) seen from the sample after
// the turntable turned it by `turntable_rad`: the device turns by −θ about the holder's z axis.
Eigen::Vector3d to_turned_frame(const Eigen::Vector3d& device_vector, double turntable_rad);

// The sample's frame at one turntable step (the holder frame, turned with the turntable):
// x_sample = rotation · x_device + translation. The holder turns by θ about the turntable axis,
// x_device = R(a, θ)(x_holder − p) + p, so rotation = R(a, −θ) and translation = p − R(a, −θ) p.
struct StepFrame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d point(const Eigen::Vector3d& device) const { return rotation * device + translation; }
  Eigen::Vector3d direction(const Eigen::Vector3d& device) const { return rotation * device; }
  Eigen::Vector3d device_point(const Eigen::Vector3d& sample) const { return rotation.transpose() * (sample - translation); }
};
StepFrame step_frame(double turntable_rad, const TurntableAxis& axis = {});
// Step `step` of the capture (its angle, its turntable axis); std::out_of_range past the angles.
StepFrame step_frame(const Capture& capture, std::uint32_t step);

// Normalised image coordinates with radial distortion removed (fixed-point iteration).
Eigen::Vector2d undistort(double xd, double yd, double k1, double k2);

struct PixelRay {
  Eigen::Vector3d origin, direction;  // turned frame, centred on the turntable axis; direction unit length
  double falloff = 1;                 // the camera's vignetting at this pixel (1 − v(1 − cos⁴))
};

// The ray through image point (x, y) in pixels (pixel centres at +0.5).
PixelRay camera_ray(const CaptureCamera& camera, double x, double y, const StepFrame& step);
inline PixelRay camera_ray(const CaptureCamera& camera, double x, double y, double turntable_rad) {
  return camera_ray(camera, x, y, step_frame(turntable_rad));
}

// Where a point of the turned frame lands in the camera, in pixels (centres at +0.5), with the
// radial distortion applied; nothing when the point is behind the camera.
std::optional<Eigen::Vector2d> project_to_camera(const CaptureCamera& camera, const Eigen::Vector3d& point, const StepFrame& step);
inline std::optional<Eigen::Vector2d> project_to_camera(const CaptureCamera& camera, const Eigen::Vector3d& point, double turntable_rad) {
  return project_to_camera(camera, point, step_frame(turntable_rad));
}

// Where a ray meets the holder plane z = 0, if it does in front of the camera.
bool hit_holder_plane(const PixelRay& ray, Eigen::Vector3d& point);

}  // namespace spax
