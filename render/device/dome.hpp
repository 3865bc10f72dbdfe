// builtin:dome — a Bonn-DOME-like hemisphere for whole objects (Schwartz et al. 2011): cameras on
// rings of a hemisphere of radius 650 mm whose flashes are the lights (every camera sees the
// object under every flash), one projector moved to several positions (five 60° azimuth steps
// 15° above the horizon, then two at 70°; 1024 × 768), HDR exposure brackets, optionally a filter wheel in
// front of the flashes. The object stands in the dark at the centre (no holder, no turntable),
// inside a volume 160 mm across and 120 mm tall. The default counts are reduced so a capture
// of builtin:vase simulates in minutes; cameras = 151 is the DOME's own count.
#pragma once
#include "render/device/capture.hpp"

namespace spax {

struct DomeOptions {
  std::uint32_t resolution = 160;   // camera pixels per side
  std::uint32_t cameras = 15;       // on rings plus one at the zenith (151: the Bonn DOME)
  std::uint32_t exposures = 2;      // brackets of each flash frame, ×4 apart
  double shortest_exposure_s = 0.004;
  std::uint32_t filters = 0;        // filter wheel in front of the flashes (0: none)
  bool projector = true;
  // A projector's pixel is 0.17 mm at the object: its stripes' edges limit the triangulation
  // (320 × 240 left lumps of 0.1 mm on the vase's mesh; this gives a mesh accurate to 0.02 mm).
  std::uint32_t projector_width = 1024, projector_height = 768;
  std::uint32_t projector_positions = 7;  // the first five 15° above the horizon, the rest at 70°
  bool dark_frames = true;
};

inline constexpr double kDomeVolumeDiameterMm = 160, kDomeVolumeHeightMm = 120;

// The device and the frame plan (frames in cam<C>.tif, one page per frame). InputError for
// counts that make no capture.
Capture dome_capture_plan(const DomeOptions& options);

}  // namespace spax
