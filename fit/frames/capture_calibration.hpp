// A whole capture → calibrated HDR frames: brackets grouped per (camera, step, light, filter,
// pattern) and merged with the sensor model, dark level from the dark frames, flat field from
// the camera's fall-off, and every lit frame scaled by the reflectance standards in its view.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "fit/frames/frame_spill.hpp"
#include "render/device/capture.hpp"

namespace spax {

// The reference geometry of the calibrated unit: a light at this distance, facing the surface.
inline constexpr double kReferenceDistanceMm = 400;

struct StandardReading {
  std::string id;
  std::size_t pixels = 0;
  double reference = 0;  // the standard's reflectance weighted by the frame's band
  double measured = 0;   // from this frame with the scale fitted to the other standards
};

struct CalibratedFrame {
  std::string camera, light, filter;
  std::uint32_t step = 0;
  int pattern = -1;
  std::vector<std::size_t> sources;  // indices into Capture::frames, increasing exposure
  std::uint32_t width = 0, height = 0;
  // Lit frames: the radiance relative to a white diffuser facing the light at
  // kReferenceDistanceMm, per pixel (so a Lambertian surface of reflectance ρ reads
  // ρ·cos θi·(400 mm / d)²). Pattern frames: photo-electrons per second, flat-fielded.
  std::vector<float> value, variance;
  std::vector<std::uint8_t> flags;  // HdrFlag bits
  // Spilled (CalibrationOptions::spill): the pixels are in that file from spill_at, value and
  // variance still to be multiplied by spill_scale and its square, and the three vectors empty.
  std::shared_ptr<const FrameSpill> spill;
  std::uint64_t spill_at = 0;
  float spill_scale = 1;
  bool calibrated = false;          // false for pattern frames (the standards see the pattern)
  double scale = std::numeric_limits<double>::quiet_NaN();            // K: e⁻/s of the reference white
  double band_correction = std::numeric_limits<double>::quiet_NaN();  // measured / device-predicted K, relative to the white LEDs
  std::vector<StandardReading> standards;
  std::string scale_from;  // a camera whose standards gave the scale (none of its own in view), or empty
};

// A frame's pixels wherever they are: in the frame, or read back from its spill into a buffer.
struct FramePixels {
  const float* value = nullptr;
  const float* variance = nullptr;
  const std::uint8_t* flags = nullptr;
};
struct FramePixelBuffer {
  std::vector<float> value, variance;
  std::vector<std::uint8_t> flags;
};
FramePixels frame_pixels(const CalibratedFrame& frame, FramePixelBuffer& buffer);

struct CaptureCalibration {
  std::vector<CalibratedFrame> frames;
  struct DarkLevel {
    std::string camera;
    double exposure_s, mean_dn, model_dn;  // measured, and the manifest's black level + dark current × t
    std::size_t frames;
  };
  std::vector<DarkLevel> dark_levels;
  // Gain and read noise estimated by photon transfer, for cameras whose manifest left them out.
  struct NoiseEstimate {
    std::string camera;
    double gain, read_noise;
    std::size_t pixels;
  };
  std::vector<NoiseEstimate> noise_estimates;
  // Each standard over every calibrated frame: the mean relative error of its leave-one-out
  // readings, weighted by their shot-noise precision (∝ K · reference · pixels).
  struct StandardSummary {
    std::string id;
    std::size_t frames = 0;
    double relative_error = 0;
  };
  std::vector<StandardSummary> standards;
};

// Reads the DN of capture.frames[index] (width × height of its camera).
using FrameReader = std::function<std::vector<std::uint16_t>(std::size_t index)>;

struct CalibrationOptions {
  // Each frame's pixels go to this file as soon as the frame is calibrated (a capture larger than
  // memory); none: they stay in the frames.
  std::shared_ptr<FrameSpill> spill;
  bool pattern_pixels = true;  // false: the structured-light frames' pixels are dropped (a scan decodes them itself)
};

// Throws InputError naming the frames for brackets with equal exposures, stacks clipped
// everywhere, and lit frames with no reflectance standard in view of any camera.
CaptureCalibration calibrate_capture(const Capture& capture, const FrameReader& read,
                                     const std::function<void(double)>& progress = {}, const CalibrationOptions& options = {});

// A short name for a calibrated frame, unique within a capture: cam0_step1_w3, cam0_step1_c0_f400, cam0_step1_p12.
std::string calibrated_frame_name(const CalibratedFrame& frame);

}  // namespace spax
