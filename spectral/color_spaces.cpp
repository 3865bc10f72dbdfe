#include "spectral/color_spaces.hpp"

namespace spax {
namespace {
constexpr double kEpsilon = 216.0 / 24389.0;
constexpr double kKappa = 24389.0 / 27.0;

double lab_f_inverse(double f) {
  const double cube = f * f * f;
  return cube > kEpsilon ? cube : (116.0 * f - 16.0) / kKappa;
}
}  // namespace

Eigen::Vector3d xyz_to_xyY(const Eigen::Vector3d& xyz) {
  const double sum = xyz.sum();
  if (sum == 0) return {0, 0, 0};
  return {xyz.x() / sum, xyz.y() / sum, xyz.y()};
}

Eigen::Vector3d xyY_to_xyz(const Eigen::Vector3d& xyY) {
  if (xyY.y() == 0) return {0, 0, 0};
  return {xyY.x() * xyY.z() / xyY.y(), xyY.z(), (1.0 - xyY.x() - xyY.y()) * xyY.z() / xyY.y()};
}

Eigen::Vector3d xy_to_xyz(const Eigen::Vector2d& xy, double Y) { return xyY_to_xyz({xy.x(), xy.y(), Y}); }

Eigen::Vector3d xyz_to_lab(const Eigen::Vector3d& xyz, const Eigen::Vector3d& white) {
  const double fx = lab_f(xyz.x() / white.x()), fy = lab_f(xyz.y() / white.y()), fz = lab_f(xyz.z() / white.z());
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}

Eigen::Vector3d lab_to_xyz(const Eigen::Vector3d& lab, const Eigen::Vector3d& white) {
  const double fy = (lab.x() + 16.0) / 116.0;
  const double fx = fy + lab.y() / 500.0;
  const double fz = fy - lab.z() / 200.0;
  // Y from L directly below the knee keeps the inverse exact there.
  const double yr = lab.x() > kKappa * kEpsilon ? fy * fy * fy : lab.x() / kKappa;
  return {lab_f_inverse(fx) * white.x(), yr * white.y(), lab_f_inverse(fz) * white.z()};
}

Eigen::Vector3d lab_to_lch(const Eigen::Vector3d& lab) {
  double h = std::atan2(lab.z(), lab.y()) * 180.0 / M_PI;
  if (h < 0) h += 360.0;
  return {lab.x(), std::hypot(lab.y(), lab.z()), h};
}

Eigen::Vector3d lch_to_lab(const Eigen::Vector3d& lch) {
  const double h = lch.z() * M_PI / 180.0;
  return {lch.x(), lch.y() * std::cos(h), lch.y() * std::sin(h)};
}

static Eigen::Vector2d uv_prime(const Eigen::Vector3d& xyz) {
  const double d = xyz.x() + 15.0 * xyz.y() + 3.0 * xyz.z();
  if (d == 0) return {0, 0};
  return {4.0 * xyz.x() / d, 9.0 * xyz.y() / d};
}

Eigen::Vector3d xyz_to_luv(const Eigen::Vector3d& xyz, const Eigen::Vector3d& white) {
  const double yr = xyz.y() / white.y();
  const double L = yr > kEpsilon ? 116.0 * std::cbrt(yr) - 16.0 : kKappa * yr;
  const Eigen::Vector2d uv = uv_prime(xyz), uvn = uv_prime(white);
  if (xyz.isZero()) return {0, 0, 0};
  return {L, 13.0 * L * (uv.x() - uvn.x()), 13.0 * L * (uv.y() - uvn.y())};
}

Eigen::Vector3d luv_to_xyz(const Eigen::Vector3d& luv, const Eigen::Vector3d& white) {
  if (luv.x() <= 0) return {0, 0, 0};
  const Eigen::Vector2d uvn = uv_prime(white);
  const double u = luv.y() / (13.0 * luv.x()) + uvn.x();
  const double v = luv.z() / (13.0 * luv.x()) + uvn.y();
  const double fy = (luv.x() + 16.0) / 116.0;
  const double Y = (luv.x() > kKappa * kEpsilon ? fy * fy * fy : luv.x() / kKappa) * white.y();
  const double X = Y * 9.0 * u / (4.0 * v);
  const double Z = Y * (12.0 - 3.0 * u - 20.0 * v) / (4.0 * v);
  return {X, Y, Z};
}

Eigen::Vector2d xyz_to_uv1960(const Eigen::Vector3d& xyz) {
  const double d = xyz.x() + 15.0 * xyz.y() + 3.0 * xyz.z();
  return {4.0 * xyz.x() / d, 6.0 * xyz.y() / d};
}

}  // namespace spax
