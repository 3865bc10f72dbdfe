// Structured-light triangulation: each decoded camera pixel's ray against the ray of the
// projector pixel it saw, both from the calibrated poses, into the sample-holder frame (which
// turns with the turntable, so every view lands in the same frame).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "fit/geometry/gray_code_decode.hpp"
#include "render/device/capture.hpp"

namespace spax {

struct SurfacePoint {
  Eigen::Vector3d position;  // mm, holder frame centred on the turntable axis, z up from the holder
  float gap_mm;              // closest distance between the two rays
  std::uint16_t view = 0;    // the view (camera, step, projector position) it came from, in the result's list
};

// Points of one view (a camera at a turntable step, lit from one projector position); pairs
// whose rays pass further apart than `max_gap_mm` are dropped.
std::vector<SurfacePoint> triangulate_view(const Capture& capture, const CaptureCamera& camera, std::uint32_t step, const DecodedView& decoded,
                                           double max_gap_mm = 1.0, std::uint32_t projector_position = 0);

// Each point's mean distance to its k nearest neighbours among the points of the 27 cells
// (`cell_mm` a side, from the origin) around its own, each distance capped at 2 · cell_mm and
// missing neighbours counted as 2 · cell_mm, so isolated points score high. In parallel.
std::vector<double> neighbour_scores(const std::vector<SurfacePoint>& points, std::size_t k, double cell_mm);

// Statistical outlier removal: a point goes when its mean distance to its k nearest neighbours
// exceeds the median of that by `sigmas` robust σ (over all points, or with `per_view` over its
// own view's points only: where several views overlap the pooled cloud is many times denser than
// where one view saw, and a pooled median would take the one-view parts for outliers); then
// fragments (connected within `link_mm`) holding under `min_fraction` of the points go too,
// unless `agreeing_views` (> 0) views or more triangulated points of the fragment: surface that
// independent views agree on is real however little of it there is (the floor of a vase, seen
// only through its mouth).
struct OutlierOptions {
  std::size_t k = 8;
  double sigmas = 4, link_mm = 3, min_fraction = 0.01;
  bool per_view = false;
  std::size_t agreeing_views = 0;
};
// Returns what stays.
std::vector<SurfacePoint> remove_outliers(const std::vector<SurfacePoint>& points, const OutlierOptions& options = {});

}  // namespace spax
