#include "render/device/device_parts.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace spax {

Pose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-9) right = forward.cross(Eigen::Vector3d::UnitY());
  right.normalize();
  const Eigen::Vector3d down = forward.cross(right);
  Pose p;
  p.rotation.col(0) = right;
  p.rotation.col(1) = down;
  p.rotation.col(2) = forward;
  p.translation = eye;
  return p;
}

Eigen::Vector3d on_sphere(double radius, double inclination, double azimuth) {
  return radius * Eigen::Vector3d(std::sin(inclination) * std::cos(azimuth), std::sin(inclination) * std::sin(azimuth), std::cos(inclination));
}

SampledSpectrum sampled_spectrum(const char* name, double start, double end, double step, double (*f)(double, double, double), double a, double b) {
  SampledSpectrum s{name, {}, {}};
  for (double nm = start; nm <= end + 1e-9; nm += step) s.wavelengths.push_back(nm), s.values.push_back(f(nm, a, b));
  return s;
}

CaptureCamera machine_vision_camera(const std::string& id, std::uint32_t resolution, double focal_px, const Pose& pose) {
  CaptureCamera cam;
  cam.id = id;
  cam.width = cam.height = resolution;
  cam.focal_px = focal_px;
  cam.cx = cam.cy = 0.5 * resolution;
  cam.pixel_um = 3.45;
  cam.pose = pose;
  cam.sensor = SensorModel{2.5, 2.5, 1.0, 64, 10000, 12};  // 2.5 e⁻/DN: full well ≈ 4000 DN of 4095
  cam.qe = sampled_spectrum("qe", 380, 780, 10, [](double nm, double peak, double width) { return 0.72 * std::exp(-std::pow((nm - peak) / width, 2)); }, 530, 170);
  return cam;
}

}  // namespace spax
