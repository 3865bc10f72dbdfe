// Geometric self-calibration of a capture's device from its own frames: the holder's ArUco
// markers in every camera and turntable step (OpenCV), a first pose per camera from them (PnP),
// then one bundle adjustment (Ceres) of every camera's intrinsics (f, principal point, k1, k2)
// and pose, the turntable's axis and angles, and the projector's pose and intrinsics, over the
// marker corners (reprojection error, px) and the decoded Gray-code correspondences (the
// distance, in projector pixels, of the projector pixel a camera pixel saw from that pixel's
// epipolar line), with Huber losses and priors on every pose and intrinsic (the device's
// stated tolerance: a planar marker field leaves each camera a near-degenerate family).
// The gauge is the holder's: markers in millimetres, the device frame the holder's at angle 0.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "fit/frames/capture_calibration.hpp"
#include "render/device/capture.hpp"
#include "render/device/device_tolerance.hpp"

namespace spax {

struct DeviceCalibrationOptions {
  std::size_t correspondences_per_view = 3000;  // Gray-code pairs per view in the adjustment (a regular subset)
  std::size_t min_markers = 3;                  // a camera must see this many in some step
  double max_change_mm = 25, max_change_deg = 10;  // from the nominal pose: more is not this device
  // The device's stated tolerance, the σ of the priors that hold each pose and intrinsic near
  // the nominal where the data cannot decide: 2 mm, 1°, focal length 1 % and principal point 1 %
  // of the width (what spax simulate --device-tolerance 2,1 builds to).
  DeviceTolerance tolerance{2, 1, 0.01};
  double distortion_prior = 0.1;  // σ of k1 and k2
  std::function<void(double)> progress;
};

// How far one device's geometry is from another's (calibrated − nominal, or against a truth).
struct PoseChange {
  std::string id;
  double position_mm = 0, rotation_deg = 0, focal_rel = 0, cx_px = 0, cy_px = 0;
};
struct DeviceDifference {
  std::vector<PoseChange> cameras;
  PoseChange projector;
  std::vector<PoseChange> projector_positions;  // where else the projector stood (positions 1, 2, …)
  double axis_tilt_deg = 0, axis_offset_mm = 0, angle_max_deg = 0;
  double camera_position_mm_max() const;
  double camera_rotation_deg_max() const;
  double focal_rel_max() const;  // cameras and projector
  double projector_position_mm_max() const;    // over all its positions
  double projector_rotation_deg_max() const;
};
// InputError when the devices do not have the same cameras, steps and projector.
DeviceDifference device_difference(const Capture& from, const Capture& to);

struct DeviceCalibration {
  Capture capture;  // the device as calibrated (frames as they were)
  DeviceDifference change;  // against the nominal device
  struct View {
    std::string camera;
    std::uint32_t step;
    std::size_t markers;
    double marker_rms_px;
  };
  std::vector<View> views;
  std::size_t marker_corners = 0, correspondences = 0, correspondences_dropped = 0;
  double marker_rms_px = 0, structured_light_rms_px = 0;  // after the adjustment, over what it kept
  double marker_rms_nominal_px = 0;                       // the same corners under the nominal device
  int iterations = 0;
  double detection_s = 0, adjustment_s = 0;
};

// InputError naming the camera and step when a camera sees too few markers, the dictionary is
// not one OpenCV defines, a nominal pose is further from the markers' than the options allow,
// or the adjustment does not converge.
DeviceCalibration calibrate_device(const Capture& capture, const FrameReader& read, const DeviceCalibrationOptions& options = {});

}  // namespace spax
