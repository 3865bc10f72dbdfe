#include "spectral/reflectance_integration.hpp"

#include <cmath>
#include <memory>

#include "spectral/astm_weights.hpp"
#include "spectral/colorimetry.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

bool on_e308_grid(const std::vector<double>& w, int step) {
  return step > 0 && w.front() >= 360 && w.back() <= 830 && std::abs(std::remainder(w.front() - 360, step)) < 1e-9;
}

}  // namespace

ReflectanceIntegration reflectance_integration(const Observer& observer, const SampledSpectrum& illuminant, const std::vector<double>& wavelengths,
                                               std::string_view method, const std::optional<WavelengthGrid>& grid) {
  if (method != "auto" && method != "cie015" && method != "astm-e308" && method != "astm-e308-bandpass")
    throw InputError("--method '" + std::string(method) + "': use auto, cie015, astm-e308 or astm-e308-bandpass");
  if (wavelengths.size() < 2) throw InputError("reflectance integration: fewer than 2 wavelengths");
  const int step = regular_interval_nm(wavelengths);
  const bool e308 = method.starts_with("astm-e308") || (method == "auto" && !grid && step > 5 && on_e308_grid(wavelengths, step));
  ReflectanceIntegration out;
  if (e308) {
    if (grid) throw InputError("--grid applies to the cie015 method, not to ASTM E308's weights at the data's own wavelengths");
    if (step < 2 || !on_e308_grid(wavelengths, step))
      throw InputError("ASTM E308 weights need data at a regular whole-nm interval on the grid through 360 nm (e.g. 380, 390, ... nm); these wavelengths are not");
    const bool bandpass = method == "astm-e308-bandpass";
    auto w = std::make_shared<MeasuredIntervalWeights>(astm_e308_weights(observer, illuminant, wavelengths.front(), wavelengths.back(), step, bandpass));
    out.method = std::string(bandpass ? "astm-e308-bandpass" : "astm-e308") + " (ASTM E2022 weights at " + std::to_string(step) + " nm, " +
                 format_number(wavelengths.front()) + "-" + format_number(wavelengths.back()) + " nm" + (bandpass ? ", bandpass corrected" : "") + ")";
    out.white = w->white;
    out.xyz = [w](const std::vector<double>& v) { return w->xyz(v); };
    return out;
  }
  const WavelengthGrid g = grid ? *grid : kDefaultIntegrationGrid;
  auto w = std::make_shared<TristimulusWeights>(TristimulusWeights::for_reflectance(observer, illuminant, g));
  out.method = "cie015 (sums at " + g.to_string() + ", the data interpolated linearly, its end values held)";
  out.white = w->white;
  out.xyz = [w, wavelengths](const std::vector<double>& v) { return w->xyz(SampledSpectrum{"", wavelengths, v}); };
  return out;
}

}  // namespace spax
