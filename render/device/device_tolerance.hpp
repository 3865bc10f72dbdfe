// A real device is never its factory drawing: `spax simulate --device-tolerance` renders with a
// perturbed device (the truth) and writes the nominal one to manifest.xml, as a real device's
// factory file would be, so calibration has something real to recover.
#pragma once
#include <cstdint>
#include <string>

#include "render/device/capture.hpp"

namespace spax {

struct DeviceTolerance {
  double position_mm = 0;    // each camera's and the projector's position, the turntable axis' offset: up to this far
  double rotation_deg = 0;   // their orientations and the axis' tilt: up to this angle, about a random axis
  double intrinsics = 0.01;  // focal lengths by up to this fraction, principal points by up to this fraction of the width
  // The turntable's angles (every step but the first, which defines the device frame) by up to
  // this fraction of rotation_deg: a stepper's errors are far smaller than a mount's.
  double angle_fraction = 0.1;
};

// Parses "MM,DEG" or "MM,DEG,FRACTION" (simulate's --device-tolerance, calibrate's
// --tolerance); InputError naming the option.
DeviceTolerance parse_device_tolerance(const std::string& text, const std::string& option = "--device-tolerance");

// The device as it really is: every camera's and the projector's pose and intrinsics, the
// turntable's axis and angles perturbed by seeded uniform amounts within the tolerance.
// Lights, filters, standards, markers and frames are the nominal ones.
Capture perturbed_device(const Capture& nominal, const DeviceTolerance& tolerance, std::uint64_t seed);

}  // namespace spax
