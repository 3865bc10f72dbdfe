#include "render/device/device_parts.hpp"

#include <algorithm>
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

std::vector<CaptureFilter> filter_wheel(std::uint32_t count) {
  std::vector<CaptureFilter> wheel;
  for (std::uint32_t k = 0; k < count; ++k) {
    const double centre = count == 1 ? 550 : 400 + 300.0 * k / (count - 1), fwhm = 30;
    wheel.push_back({"f" + std::to_string(static_cast<int>(std::lround(centre))), centre, fwhm,
                     sampled_spectrum("transmission", 380, 780, 2, [](double nm, double mid, double w) {
                       const double sigma = w / 2.3548200450309493;  // FWHM = 2 √(2 ln 2) σ
                       return 0.9 * std::exp(-0.5 * std::pow((nm - mid) / sigma, 2));
                     }, centre, fwhm)});
  }
  return wheel;
}

CaptureProjector gray_code_projector(std::uint32_t width, std::uint32_t height, double distance_mm, double half_field_mm, const Pose& pose,
                                     double ambient) {
  CaptureProjector p;
  p.width = width, p.height = height;
  p.focal_px = 0.5 * width * distance_mm / half_field_mm;
  p.cx = 0.5 * width, p.cy = 0.5 * height;
  p.pose = pose;
  p.black_level = 0.02;
  p.ambient = ambient;
  return p;
}

std::vector<double> dark_frame_times(std::uint32_t exposures, double shortest, std::initializer_list<double> others) {
  std::vector<double> times;
  for (std::uint32_t e = 0; e < exposures; ++e) times.push_back(shortest * std::pow(4.0, e));
  for (double t : others)
    if (t > 0) times.push_back(t);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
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
