// Self-calibration of a device that has no markers in view (a dome around a whole object) from
// its structured light alone: a Ceres bundle adjustment of 3D points and the whole device.
//
// Points are where the projector's pixels land: a regular grid of projector coordinates q per
// projector position (and turntable step). Each camera that decoded the region finds q to a
// fraction of a pixel by inverting the affine map from its 3×3 pixel neighbourhood to the
// decoded projector pixels (each codeword is quantised to ±½ projector pixel; nine of them fix
// the map far finer). So one point has an exact projector observation and one sub-pixel
// observation in every camera that saw it: the correspondences of all cameras and positions
// pooled through the projector's codewords, as the Bonn DOME pools them. The adjustment then
// moves every camera's intrinsics (f, principal point, k1, k2) and pose, the projector's
// intrinsics and the pose of each of its positions, and the points, minimising reprojection
// error (Huber) under priors from the device's tolerance.
//
// The gauge: with nothing of known size in view, the similarity (7 degrees of freedom) that
// moves every optic and point together is not in the data; the priors hold it at the nominal
// device's, so the result is in the manifest's frame to the accuracy of the nominal poses'
// mean (their errors average over all cameras and positions).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fit/calibration/device_calibration.hpp"
#include "fit/geometry/gray_code_decode.hpp"

namespace spax {

struct StructuredLightAdjustmentOptions {
  std::size_t grid_points = 12000;  // projector coordinates sampled per position (a regular grid)
  DeviceTolerance tolerance{2, 1, 0.01};  // the priors' σ, as DeviceCalibrationOptions
  double distortion_prior = 0.1;
  double max_residual_px = 2;    // a camera observation further off after the first solve is dropped
  double max_fit_px = 1;         // a neighbourhood whose codewords stray further from one affine map (an edge) finds nothing
  double max_optic_rms_px = 1;  // an optic whose observations stay further off after it: the adjustment refuses the device
  double keep_nominal_ratio = 1.5;  // the nominal device kept unless the adjustment lowers the error by more than this factor
  double max_change_mm = 25, max_change_deg = 10;  // from the nominal pose: more is not this device
  std::size_t min_shared = 20;   // points a camera and a projector position must share to count as overlapping
  DecodeOptions decode;
  std::function<void(double)> progress;
};

struct StructuredLightAdjustment {
  Capture capture;          // the device as adjusted
  DeviceDifference change;  // against the nominal device
  std::size_t points = 0, multi_camera_points = 0;  // points kept; of them seen by two cameras or more
  std::size_t observations = 0, dropped = 0;        // camera observations kept; dropped as outliers
  double rms_px = 0;          // camera reprojection error after the adjustment
  double rms_nominal_px = 0;  // the same with the nominal device (the points adjusted alone)
  bool kept_nominal = false;  // the nominal device explained the light as well: kept as it is
  int iterations = 0;
  double decode_s = 0, adjustment_s = 0;
};

// Where one decoded view saw the projector's grid points (q = ((c + ½)·stride, (r + ½)·stride) for
// c < grid_columns, r < grid_rows): per grid point found (index r · grid_columns + c), the camera
// position in pixels (centres at +0.5). `max_fit` is the neighbourhood's largest RMS misfit to
// one affine map, in projector pixels.
std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> projector_grid_in_view(const DecodedView& view, std::uint32_t width, std::uint32_t height, std::uint32_t stride,
                                                                              std::uint32_t grid_columns, std::uint32_t grid_rows, double max_fit);

// InputError when the capture has no projector or no pattern frames, when the cameras and
// projector positions fall into groups that share no surface (views that do not overlap), or when
// the adjustment fails.
StructuredLightAdjustment adjust_to_structured_light(const Capture& nominal, const FrameReader& read, const StructuredLightAdjustmentOptions& options = {});

}  // namespace spax
