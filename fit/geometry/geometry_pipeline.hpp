// A capture's geometry end to end: HDR pattern frames → Gray-code decoding per view →
// triangulation → one point cloud in the holder frame → outliers removed → height raster.
#pragma once
#include <string>
#include <vector>

#include "fit/frames/capture_calibration.hpp"
#include "fit/geometry/gray_code_decode.hpp"
#include "fit/geometry/height_from_points.hpp"
#include "fit/share/rank_share.hpp"
#include "fit/geometry/triangulation.hpp"

namespace spax {

struct GeometryOptions {
  double pitch_mm = 1.0;
  double extent_mm = 0;  // 0: the square inside the reflectance standards (or the holder)
  double max_gap_mm = 1.0;
  DecodeOptions decode;
  bool keep_points = true;  // false: GeometryResult::points left empty (a scan needs only the raster)
  // false: a whole object's capture: the views' cloud only, no height raster (a heightfield
  // cannot hold an object).
  bool raster = true;
  // A whole object on a holder (a turntable's top, holder_mm > 0) stands on z = 0, which the
  // cameras see around it and the projector lights: points below this height are the support,
  // not the object, and are dropped (the mesh closes its base on the plane instead). A dome's
  // object stands in the dark (holder_mm 0): nothing is dropped.
  double support_clearance_mm = 1.0;
};

struct GeometryResult {
  HeightRaster raster;
  std::vector<SurfacePoint> points;  // after outlier removal (GeometryOptions::keep_points)
  std::size_t point_count = 0;       // of them, kept or not
  struct View {
    std::string camera;
    std::uint32_t step;
    std::uint32_t projector_position;
    std::size_t decoded, shadowed, uncertain, points;
  };
  std::vector<View> views;
  std::size_t outliers = 0;
  double views_seconds = 0, cloud_seconds = 0;  // decoding and triangulating the views; outlier removal and the raster
};

// One view's (camera, turntable step, projector position) Gray code decoded: only its pattern
// frames and its camera's dark frames are calibrated (no standards involved). InputError when
// the capture has no projector or the view lacks a pattern frame (named).
DecodedView decode_view(const Capture& capture, const FrameReader& read, const std::string& camera, std::uint32_t step, const DecodeOptions& options = {},
                        std::uint32_t projector_position = 0);

// InputError when the capture has no projector, a view lacks a pattern frame (named), or no
// pixel decodes anywhere. `share`: the views decoded and triangulated by the ranks in turn, the
// points joined in view order on every rank (the same result for any rank count).
GeometryResult reconstruct_geometry(const Capture& capture, const FrameReader& read, const GeometryOptions& options = {}, const RankShare& share = {});

}  // namespace spax
