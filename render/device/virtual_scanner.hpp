// The virtual scanner: renders every frame of a capture plan from a Material with the device's
// geometry (pinhole cameras with radial distortion, the turntable, LED and projector light,
// shadows from the heightfield, reflectance standards on the holder) and its sensor model.
#pragma once
#include <cstdint>
#include <functional>

#include "render/device/band_response.hpp"
#include "render/device/capture.hpp"
#include "render/material/material.hpp"

namespace spax {

struct SimulationOptions {
  bool noise = true;
  std::uint64_t seed = 1;
  // Electrons a perfect white diffuser facing a white LED at 400 mm collects in 4 ms.
  double white_electrons = 8000;
  std::function<void(double)> progress;  // fraction of frames done
};

// The expected photo-electrons of one frame, per pixel (no noise), row-major.
std::vector<double> frame_electrons(const Material& material, const Capture& capture, const CaptureFrame& frame,
                                    const SimulationOptions& options);

// Every frame as sensor readings, in the order of capture.frames. Deterministic for a seed and
// any thread count.
std::vector<std::vector<std::uint16_t>> simulate_frames(const Material& material, const Capture& capture,
                                                        const SimulationOptions& options);

}  // namespace spax
