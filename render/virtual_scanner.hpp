// The virtual scanner: renders every frame of a capture plan from a Material with the device's
// geometry (pinhole cameras with radial distortion, the turntable, LED and projector light,
// shadows from the heightfield, reflectance standards on the holder) and its sensor model.
#pragma once
#include <cstdint>
#include <functional>

#include "render/capture.hpp"
#include "render/material.hpp"

namespace spax {

struct SimulationOptions {
  bool noise = true;
  std::uint64_t seed = 1;
  // Electrons a perfect white diffuser facing a white LED at 400 mm collects in 4 ms.
  double white_electrons = 8000;
  std::function<void(double)> progress;  // fraction of frames done
};

// A device band (light SPD × filter × camera QE; no filter: nullptr) integrated at 1 nm over
// 380–780 nm against the tent functions of `grid`: Σ_k response_k f_k is the exact integral of
// the band against the piecewise-linear spectrum f on the grid. The forward model's bands, and
// the rows the fit reconstructs spectra from.
std::vector<double> band_response(const SampledSpectrum& spd, const CaptureFilter* filter, const SampledSpectrum& qe, const WavelengthGrid& grid);

// The expected photo-electrons of one frame, per pixel (no noise), row-major.
std::vector<double> frame_electrons(const Material& material, const Capture& capture, const CaptureFrame& frame,
                                    const SimulationOptions& options);

// Every frame as sensor readings, in the order of capture.frames. Deterministic for a seed and
// any thread count.
std::vector<std::vector<std::uint16_t>> simulate_frames(const Material& material, const Capture& capture,
                                                        const SimulationOptions& options);

}  // namespace spax
