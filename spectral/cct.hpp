// Correlated colour temperature and Duv: the temperature of the Planckian radiator nearest
// in CIE 1960 (u, v), found numerically on the locus computed from Planck's law.
#pragma once
#include <Eigen/Core>

namespace spax {

struct ColorTemperature {
  double cct;  // kelvin
  double duv;  // signed distance from the locus in (u, v); positive above it (greener)
};

// From CIE 1931 chromaticity (x, y); the locus uses the CIE 1931 observer at 1 nm, 360..830 nm.
// Valid between 1000 K and 100000 K; outside that range cct is the nearest end.
ColorTemperature correlated_color_temperature(const Eigen::Vector2d& xy);

}  // namespace spax
