// What one frame of a device measures: the band of light SPD × filter × camera QE, as weights on a
// wavelength grid. The virtual scanner renders frames through it; the fit reconstructs spectra from it.
#pragma once
#include <vector>

#include "render/device/capture.hpp"
#include "spectral/spectral_table.hpp"
#include "spectral/wavelength_grid.hpp"

namespace spax {

// A device band (light SPD × filter × camera QE; no filter: nullptr) integrated at 1 nm over
// 380–780 nm against the tent functions of `grid`: Σ_k response_k f_k is the exact integral of
// the band against the piecewise-linear spectrum f on the grid. The forward model's bands, and
// the rows the fit reconstructs spectra from.
std::vector<double> band_response(const SampledSpectrum& spd, const CaptureFilter* filter, const SampledSpectrum& qe, const WavelengthGrid& grid);

}  // namespace spax
