// WavelengthGrid: a regular sampling of wavelength (start, step, count, in nm).
// Every Spectrum lives on one; colorimetric sums run at the grid's step (CIE 015 summation).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace spax {

struct WavelengthGrid {
  double start = 380.0;
  double step = 5.0;
  std::size_t count = 81;

  // The grid start, start+step, ..., end (end included; it must lie on the grid).
  static WavelengthGrid range(double start, double end, double step);
  // Parses "START:END:STEP" in nm, e.g. "380:780:5"; throws InputError naming the text.
  static WavelengthGrid parse(std::string_view text);

  double operator[](std::size_t i) const { return start + step * static_cast<double>(i); }
  double end() const { return (*this)[count - 1]; }
  std::string to_string() const;
  bool operator==(const WavelengthGrid&) const = default;
};

// The grid spax integrates on unless told otherwise: the range every CIE table covers, at 5 nm.
inline constexpr WavelengthGrid kDefaultIntegrationGrid{380.0, 5.0, 81};

}  // namespace spax
