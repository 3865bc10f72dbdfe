// A turntable's axis and angles from the object itself, when no markers are in view (Rotlite's
// ICP over the steps): each step's cloud, triangulated in the device frame, must be one surface
// once turned back into the holder frame. Point-to-plane ICP with the turntable as the only
// motion — the axis' tilt and where it crosses the holder plane, every step's angle but the
// first (which defines the holder frame) — solved by Ceres under priors from the device's
// tolerance, pairs found anew each round within a radius that shrinks.
//
// A surface of revolution about the axis says nothing about the angles (the vase nearly is
// one): there the priors hold them, as the data cannot.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fit/geometry/triangulation.hpp"
#include "render/device/capture.hpp"
#include "render/device/device_tolerance.hpp"

namespace spax {

struct TurntableAlignmentOptions {
  DeviceTolerance tolerance{2, 1, 0.01};  // the priors' σ: tilt rotation_deg, offset position_mm, angles angle_fraction · rotation_deg
  std::size_t pairs = 20000;              // point-to-plane pairs per round (a regular subset of the points)
  int rounds = 8;
  double start_mm = 3, end_mm = 0.5;  // how far a pair's points may be apart: the first round, the last
  double keep_nominal_ratio = 1.2;    // the nominal turntable kept unless the steps' misfit falls by more than this factor
  // An object on the turntable's top (holder_mm > 0): the holder plane is put on the top, found
  // in the aligned cloud (fit/geometry/support_plane), and points below this clearance above it
  // are dropped as the support. 0: no support in view (nothing moved or dropped).
  double support_clearance_mm = 0;
};

struct TurntableAlignment {
  TurntableAxis axis;
  std::vector<double> angles_deg;
  bool kept_nominal = true;
  std::size_t pairs = 0;          // point pairs between steps within start_mm, with the turntable as aligned
  double misfit_mm = 0;           // their mean point-to-plane distance (the steps' misfit)
  double misfit_nominal_mm = 0;   // the same with the nominal turntable (its own pairs)
  // How far the device frame moved (mm, device frame, along the axis) to put the holder plane on
  // the support: add it to every optic's centre. Zero when kept or without a support.
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  std::size_t support_points = 0;  // dropped as the support
  double seconds = 0;
};

// `points` in the holder frame of `capture`'s turntable (as reconstruct_geometry gives them), each
// view's step in `step_of_view` and its camera's centre in the device frame in `eye_of_view`.
// Moves the points into the aligned turntable's holder frame unless the nominal is kept, and
// drops the support's. Fewer than two steps: nothing to align (kept).
TurntableAlignment align_turntable(const Capture& capture, std::vector<SurfacePoint>& points, const std::vector<std::uint32_t>& step_of_view,
                                   const std::vector<Eigen::Vector3d>& eye_of_view, const TurntableAlignmentOptions& options = {});

}  // namespace spax
