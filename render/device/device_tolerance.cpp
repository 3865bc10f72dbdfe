#include "render/device/device_tolerance.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <sstream>

#include "spectral/error.hpp"

namespace spax {
namespace {

class Perturber {
public:
  Perturber(const DeviceTolerance& t, std::uint64_t seed) : t_(t), rng_(seed * 0x9E3779B97F4A7C15ull + 0x7A11) {}

  double uniform(double half_width) { return std::uniform_real_distribution<double>(-half_width, half_width)(rng_); }
  Eigen::Vector3d direction() {
    Eigen::Vector3d d;
    do d = Eigen::Vector3d(uniform(1), uniform(1), uniform(1));
    while (d.squaredNorm() > 1 || d.squaredNorm() < 1e-6);
    return d.normalized();
  }
  // A vector of random direction and a length uniform in [0, limit].
  Eigen::Vector3d offset(double limit) { return direction() * std::abs(uniform(limit)); }
  Eigen::Matrix3d rotation(double limit_deg) {
    return Eigen::AngleAxisd(std::abs(uniform(limit_deg)) * M_PI / 180.0, direction()).toRotationMatrix();
  }
  void pose(Pose& p) {
    p.translation += offset(t_.position_mm);
    p.rotation = rotation(t_.rotation_deg) * p.rotation;
  }
  void intrinsics(double& focal, double& cx, double& cy, std::uint32_t width) {
    focal *= 1 + uniform(t_.intrinsics);
    cx += uniform(t_.intrinsics * width);
    cy += uniform(t_.intrinsics * width);
  }

private:
  DeviceTolerance t_;
  std::mt19937_64 rng_;
};

}  // namespace

DeviceTolerance parse_device_tolerance(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(x) || x < 0)
      throw InputError(option + " '" + text + "': '" + part + "' is not a non-negative number (MM,DEG or MM,DEG,FRACTION)");
    v.push_back(x);
  }
  if (v.size() < 2 || v.size() > 3) throw InputError(option + " '" + text + "': give MM,DEG or MM,DEG,FRACTION (e.g. 2,1 or 2,1,0.01)");
  if (v[0] > 50 || v[1] > 10 || (v.size() == 3 && v[2] > 0.2))
    throw InputError(option + " '" + text + "': at most 50 mm, 10° and a fraction of 0.2 (beyond that a device is not the one its file describes)");
  DeviceTolerance t;
  t.position_mm = v[0], t.rotation_deg = v[1];
  if (v.size() == 3) t.intrinsics = v[2];
  return t;
}

Capture perturbed_device(const Capture& nominal, const DeviceTolerance& t, std::uint64_t seed) {
  Capture truth = nominal;
  Perturber p(t, seed);
  for (CaptureCamera& cam : truth.cameras) {
    p.pose(cam.pose);
    p.intrinsics(cam.focal_px, cam.cx, cam.cy, cam.width);
  }
  if (truth.projector) {
    p.pose(truth.projector->pose);
    for (Pose& position : truth.projector->positions) p.pose(position);
    p.intrinsics(truth.projector->focal_px, truth.projector->cx, truth.projector->cy, truth.projector->width);
  }
  // The axis tilts by up to the angle and moves by up to the distance, in the holder's plane.
  TurntableAxis& axis = truth.turntable_axis;
  axis.direction = (p.rotation(t.rotation_deg) * axis.direction).normalized();
  Eigen::Vector3d shift = p.offset(t.position_mm);
  shift.z() = 0;
  axis.point += shift;
  for (std::size_t s = 1; s < truth.turntable_deg.size(); ++s) truth.turntable_deg[s] += p.uniform(t.angle_fraction * t.rotation_deg);
  return truth;
}

}  // namespace spax
