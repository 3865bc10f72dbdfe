// builtin:tac7 — a TAC7-style scanner as data: four cameras on an arc (5°, 22.5°, 45°, 67.5°),
// a turntable, white LEDs on the hemisphere, LEDs behind a filter wheel across 400–700 nm, a
// Gray-code projector, reflectance standards on a 14 cm holder, and the plan of every frame.
// Every count and resolution is an option so a demo capture can be small. With markers, twelve
// ArUco markers of 0.12 × the holder sit on the holder's rim, three along each edge, clear of
// the standards; the square inside them (0.6 × the holder: 120 mm on the 200 mm holder that
// simulate gives them) is the sample's.
#pragma once
#include "render/device/capture.hpp"

namespace spax {

struct Tac7Options {
  std::uint32_t resolution = 64;       // camera pixels per side
  std::uint32_t turntable_steps = 2;
  std::uint32_t exposures = 1;         // exposure brackets for the white LEDs (×4 apart)
  double shortest_exposure_s = 0.004;  // the first bracket; highlights need it short
  std::uint32_t white_leds = 30;
  std::uint32_t filtered_leds = 4;     // behind the filter wheel
  std::uint32_t filters = 10;
  std::uint32_t projector_width = 848, projector_height = 480;
  bool projector = true;
  bool vignetting = false;             // the cameras' natural cos⁴ fall-off
  bool dark_frames = true;             // one dark frame per view and exposure time
  double holder_mm = 140;
  bool markers = false;                // ArUco markers (DICT_4X4_50) around the sample area, for self-calibration
};

// The device and the frame plan (frames in cam<C>_step<S>.tif, one page per frame).
// Throws InputError for counts that make no capture (no cameras' worth of pixels, no steps, …).
Capture tac7_capture_plan(const Tac7Options& options);

}  // namespace spax
