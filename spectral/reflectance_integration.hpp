// XYZ of measured reflectances by the method their sampling calls for: ASTM E308 weights at the
// data's own wavelengths when measured at 10 or 20 nm (astm_weights.hpp), else CIE 015 sums on
// a grid (the data interpolated to it). What `spax color lab` and Python's spax.xyz use.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "spectral/observer.hpp"
#include "spectral/spectral_table.hpp"
#include "spectral/wavelength_grid.hpp"

namespace spax {

struct ReflectanceIntegration {
  std::string method;       // e.g. "astm-e308 (ASTM E2022 weights at 10 nm, 380-730 nm)"
  Eigen::Vector3d white;    // the perfect diffuser: (Xn, 100, Zn)
  std::function<Eigen::Vector3d(const std::vector<double>& values)> xyz;  // values at the data's wavelengths
};

// method: "auto" (ASTM E308 when the wavelengths are regular, coarser than 5 nm and on E308's
// grid through 360 nm; CIE 015 otherwise), "cie015", "astm-e308", "astm-e308-bandpass".
// `grid` (CIE 015 only) defaults to 380:780:5. InputError for an unknown method, or an E308
// method asked of wavelengths it cannot take.
ReflectanceIntegration reflectance_integration(const Observer& observer, const SampledSpectrum& illuminant, const std::vector<double>& wavelengths,
                                               std::string_view method = "auto", const std::optional<WavelengthGrid>& grid = std::nullopt);

}  // namespace spax
