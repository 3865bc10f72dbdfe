#include "render/device/capture_geometry.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace spax {

Eigen::Vector3d to_turned_frame(const Eigen::Vector3d& v, double turntable_rad) {
  const double c = std::cos(-turntable_rad), s = std::sin(-turntable_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

StepFrame step_frame(double turntable_rad, const TurntableAxis& axis) {
  StepFrame f;
  f.rotation = Eigen::AngleAxisd(-turntable_rad, axis.direction.normalized()).toRotationMatrix();
  f.translation = axis.point - f.rotation * axis.point;
  return f;
}

StepFrame step_frame(const Capture& capture, std::uint32_t step) {
  return step_frame(capture.turntable_deg.at(step) * M_PI / 180.0, capture.turntable_axis);
}

Eigen::Vector2d undistort(double xd, double yd, double k1, double k2) {
  if (k1 == 0 && k2 == 0) return {xd, yd};
  double x = xd, y = yd;
  for (int i = 0; i < 20; ++i) {
    const double r2 = x * x + y * y, factor = 1 + k1 * r2 + k2 * r2 * r2;
    const double nx = xd / factor, ny = yd / factor;
    const bool converged = std::abs(nx - x) + std::abs(ny - y) < 1e-15;
    x = nx, y = ny;
    if (converged) break;
  }
  return {x, y};
}

PixelRay camera_ray(const CaptureCamera& cam, double x, double y, const StepFrame& step) {
  const Eigen::Vector2d xy = undistort((x - cam.cx) / cam.focal_px, (y - cam.cy) / cam.focal_px, cam.k1, cam.k2);
  PixelRay ray;
  ray.origin = step.point(cam.pose.translation);
  ray.direction = step.direction(cam.pose.rotation * Eigen::Vector3d(xy.x(), xy.y(), 1.0)).normalized();
  ray.falloff = 1.0 - cam.vignetting * (1.0 - std::pow(1.0 / (1.0 + xy.squaredNorm()), 2));
  return ray;
}

std::optional<Eigen::Vector2d> project_to_camera(const CaptureCamera& cam, const Eigen::Vector3d& point, const StepFrame& step) {
  // The inverse of camera_ray: back to the device frame, into the camera's axes.
  const Eigen::Vector3d local = cam.pose.rotation.transpose() * (step.device_point(point) - cam.pose.translation);
  if (local.z() <= 0) return std::nullopt;
  const double x = local.x() / local.z(), y = local.y() / local.z(), r2 = x * x + y * y;
  const double factor = 1 + cam.k1 * r2 + cam.k2 * r2 * r2;
  return Eigen::Vector2d(cam.focal_px * x * factor + cam.cx, cam.focal_px * y * factor + cam.cy);
}

bool hit_holder_plane(const PixelRay& ray, Eigen::Vector3d& point) {
  if (ray.direction.z() >= 0) return false;
  point = ray.origin - ray.origin.z() / ray.direction.z() * ray.direction;
  return true;
}

}  // namespace spax
