// builtin:rotlite — a Rotlite-like rig for whole objects (Mączkowski et al.): a turntable, a
// structured-light head (two cameras either side of a Gray-code projector, 400 mm away, 30°
// above the horizon) and an arm of white LEDs from 10° to 80° of inclination that rotates about
// the turntable's axis to several angles, so each turntable step is lit from every arm position.
// The object stands on the turntable's plate, inside a volume 120 mm across and 100 mm tall
// (the rig's own 80 × 60 × 40 mm would not hold builtin:vase).
#pragma once
#include "render/device/capture.hpp"

namespace spax {

struct RotliteOptions {
  std::uint32_t resolution = 160;      // camera pixels per side
  std::uint32_t turntable_steps = 8;
  std::uint32_t arm_leds = 6;
  std::uint32_t arm_angles = 4;        // the arm's positions about the axis, 360° / N apart
  std::uint32_t exposures = 2;
  double shortest_exposure_s = 0.004;
  bool projector = true;
  std::uint32_t projector_width = 320, projector_height = 240;
  bool dark_frames = true;
};

inline constexpr double kRotliteVolumeDiameterMm = 120, kRotliteVolumeHeightMm = 100;

// The device and the frame plan (frames in cam<C>_step<S>.tif). InputError for counts that
// make no capture.
Capture rotlite_capture_plan(const RotliteOptions& options);

}  // namespace spax
