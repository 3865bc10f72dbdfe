// The holder's ArUco markers found in a view: the image they are found in (the white-LED frames
// averaged) and OpenCV's aruco detector, each corner then refined by OpenCV's cornerSubPix in a
// window sized to the marker's cells (a fixed window would reach the quiet zone's far edge).
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/frames/capture_calibration.hpp"
#include "render/device/capture.hpp"

namespace spax {

struct DetectedMarker {
  int id = 0;
  std::array<Eigen::Vector2d, 4> corners;  // pixels, centres at +0.5; OpenCV's order (marker_corners)
};

// One view's (camera, turntable step) image for detection: per pixel, the mean over its white-LED
// frames (each LED at its longest exposure that is not clipped there) of (DN − black level) /
// exposure. InputError naming the view when it has no white-LED frame.
std::vector<float> marker_image(const Capture& capture, const FrameReader& read, const std::string& camera, std::uint32_t step);

// The markers of `dictionary` in a linear image (any scale; tone-mapped to 8 bits at its 99.5th
// percentile). Markers whose id is not in `wanted` (when not empty) are dropped.
std::vector<DetectedMarker> detect_markers(std::span<const float> image, std::uint32_t width, std::uint32_t height, const std::string& dictionary,
                                           const std::vector<int>& wanted = {});

}  // namespace spax
