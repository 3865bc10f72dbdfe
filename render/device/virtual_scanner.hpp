// The virtual scanner: renders every frame of a capture plan from a Material with the device's
// geometry (pinhole cameras with radial distortion, the turntable, LED and projector light at
// any of its positions, shadows from the heightfield or the object's mesh, reflectance standards
// on the holder) and its sensor model.
#pragma once
#include <cstdint>
#include <functional>

#include "render/device/band_response.hpp"
#include "render/device/capture.hpp"
#include "render/material/appearance_surface.hpp"
#include "render/material/material.hpp"
#include "render/material/object.hpp"

namespace spax {

struct SimulationOptions {
  bool noise = true;
  std::uint64_t seed = 1;
  // Electrons a perfect white diffuser facing a white LED at 400 mm collects in 4 ms.
  double white_electrons = 8000;
  std::function<void(double)> progress;  // fraction of frames done
};

// The photo-electrons per second a white diffuser facing the capture's first white light (at
// intensity 1) at 400 mm collects: what a device's own radiometric calibration records
// (CaptureCamera::white_e_per_s) when no standard is in view.
inline constexpr double kReferenceExposure = 0.004;  // s: the exposure white_electrons are for
inline double white_rate(const SimulationOptions& options) { return options.white_electrons / kReferenceExposure; }

// The expected photo-electrons of one frame, per pixel (no noise), row-major. `offset`: where
// the turntable axis meets z = 0 in the surface's frame (a heightfield's centre; an object's
// origin, on which it stands).
std::vector<double> frame_electrons(const AppearanceSurface& surface, const Vec3& offset, const Capture& capture, const CaptureFrame& frame,
                                    const SimulationOptions& options);
std::vector<double> frame_electrons(const Material& material, const Capture& capture, const CaptureFrame& frame,
                                    const SimulationOptions& options);
// The sensor's readings of frame f for those electrons (noise seeded by the seed and f).
std::vector<std::uint16_t> frame_readings(const std::vector<double>& electrons, const Capture& capture, std::size_t f, const SimulationOptions& options);

// The frames with these indices as sensor readings, in that order (a caller streaming a capture
// asks for one file's frames at a time). Deterministic for a seed and any thread count.
std::vector<std::vector<std::uint16_t>> simulate_frames(const AppearanceSurface& surface, const Vec3& offset, const Capture& capture,
                                                        const std::vector<std::size_t>& indices, const SimulationOptions& options);
// Every frame of a flat sample or an object, in the order of capture.frames.
std::vector<std::vector<std::uint16_t>> simulate_frames(const Material& material, const Capture& capture,
                                                        const SimulationOptions& options);
std::vector<std::vector<std::uint16_t>> simulate_frames(const Object& object, const Capture& capture, const SimulationOptions& options);

}  // namespace spax
