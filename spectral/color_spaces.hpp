// Conversions between CIE colour spaces: XYZ (the hub), xyY, L*a*b*, LCh(ab), L*u*v*, and the
// 1960 UCS (u, v) used for correlated colour temperature. Whites are XYZ with Y = 100 (or 1).
#pragma once
#include <cmath>

#include <Eigen/Core>

namespace spax {

// CIE 015:2018 exact constants: ε = (6/29)³ = 216/24389, κ = (29/3)³ = 24389/27.
template <typename T>
inline T lab_f(T t) {
  constexpr T epsilon = T(216) / T(24389);
  constexpr T kappa = T(24389) / T(27);
  return t > epsilon ? std::cbrt(t) : (kappa * t + T(16)) / T(116);
}

Eigen::Vector3d xyz_to_xyY(const Eigen::Vector3d& xyz);
Eigen::Vector3d xyY_to_xyz(const Eigen::Vector3d& xyY);
// XYZ of chromaticity (x, y) at luminance Y.
Eigen::Vector3d xy_to_xyz(const Eigen::Vector2d& xy, double Y = 1.0);

Eigen::Vector3d xyz_to_lab(const Eigen::Vector3d& xyz, const Eigen::Vector3d& white);
Eigen::Vector3d lab_to_xyz(const Eigen::Vector3d& lab, const Eigen::Vector3d& white);
// LCh(ab): C = √(a² + b²), h in degrees in [0, 360).
Eigen::Vector3d lab_to_lch(const Eigen::Vector3d& lab);
Eigen::Vector3d lch_to_lab(const Eigen::Vector3d& lch);

Eigen::Vector3d xyz_to_luv(const Eigen::Vector3d& xyz, const Eigen::Vector3d& white);
Eigen::Vector3d luv_to_xyz(const Eigen::Vector3d& luv, const Eigen::Vector3d& white);

// CIE 1960 UCS: u = 4X/(X + 15Y + 3Z), v = 6Y/(X + 15Y + 3Z).
Eigen::Vector2d xyz_to_uv1960(const Eigen::Vector3d& xyz);

}  // namespace spax
