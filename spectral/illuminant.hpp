// CIE illuminants by name (A, D-series at any CCT, E, FL*, HP*, LED-*, ID*) and the Planckian
// radiator; relative spectral power as the CIE tabulates it.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "spectral/spectral_table.hpp"

namespace spax {

// Accepted names, case-insensitive:
//   A, E, D50, D55, D65, D75, ID50, ID65, FL1..FL12 (aliases F1..F12), FL3.1..FL3.15, HP1..HP5,
//   LED-B1..LED-B5, LED-BH1, LED-RGB1, LED-V1, LED-V2,
//   D<T>K  — daylight at correlated colour temperature T in 4000..25000 K (e.g. D6000K),
//   BB<T>K — a blackbody at T kelvin (e.g. BB2856K), normalised to 100 at 560 nm.
// D50 and D65 come from their CIE tables; D55 and D75 from S0, S1, S2 at 5503 K and 7504 K
// (the nominal temperatures × 1.4388/1.4380, as the CIE defines them).
// Throws InputError for an unknown name, suggesting the nearest known names.
SampledSpectrum illuminant_by_name(std::string_view name);

// The canonical names of the tabulated and named illuminants, in a stable order.
std::vector<std::string> illuminant_names();

// CIE daylight chromaticity (x_D, y_D) at a correlated colour temperature in 4000..25000 K.
Eigen::Vector2d daylight_chromaticity(double cct);

// CIE D-series SPD from S0 + M1 S1 + M2 S2 with M1, M2 rounded to three decimals (CIE 015:2018).
SampledSpectrum daylight_illuminant(double cct);

// Planck's law with c2 = 1.4388e-2 m·K, sampled at 1 nm over 300..1000 nm, 100 at 560 nm.
SampledSpectrum blackbody(double temperature);

// Spectral radiance of a blackbody in W·m⁻²·sr⁻¹·nm⁻¹ at one wavelength (nm).
double planck_radiance(double wavelength_nm, double temperature);

}  // namespace spax
