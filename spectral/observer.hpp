// Observer: the CIE standard colorimetric observers (colour-matching functions x̄, ȳ, z̄),
// from the 1 nm tables in data/, by name "1931" (2°) or "1964" (10°).
#pragma once
#include <string>
#include <string_view>

#include "spectral/spectrum.hpp"

namespace spax {

struct Observer {
  std::string name;  // "1931" or "1964"
  Spectrum xbar, ybar, zbar;  // 360–830 nm at 1 nm

  static const Observer& cie1931();
  static const Observer& cie1964();
  // "1931", "2", "1964", "10" (with or without "deg"/"°"); throws InputError otherwise.
  static const Observer& by_name(std::string_view name);
};

}  // namespace spax
