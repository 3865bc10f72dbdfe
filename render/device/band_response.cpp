#include "render/device/band_response.hpp"

#include <algorithm>

namespace spax {

std::vector<double> band_response(const SampledSpectrum& spd, const CaptureFilter* filter, const SampledSpectrum& qe,
                                  const WavelengthGrid& grid) {
  std::vector<double> r(grid.count, 0.0);
  for (int nm = 380; nm <= 780; ++nm) {
    const double l = nm;
    const double w = spd.at(l, Extrapolation::Zero) * qe.at(l, Extrapolation::Zero) * (filter ? filter->transmission.at(l, Extrapolation::Zero) : 1.0);
    const double pos = std::clamp((l - grid.start) / grid.step, 0.0, static_cast<double>(grid.count - 1));
    const std::size_t k = std::min(static_cast<std::size_t>(pos), grid.count - 1);
    const double f = pos - static_cast<double>(k);
    r[k] += w * (1 - f);
    if (f > 0) r[k + 1] += w * f;
  }
  return r;
}

}  // namespace spax
