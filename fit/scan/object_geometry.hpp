// A whole object's shape as one library call (`spax geometry --object` and `spax scan` of an
// object): the device from its own frames (markers, or a bundle adjustment to the structured
// light; a turntable's axis aligned to the steps' clouds), every view's structured light pooled
// into one cloud, its normals, a watertight Poisson mesh and the mesh's texture atlas.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fit/atlas/texture_atlas.hpp"
#include "fit/calibration/device_calibration.hpp"
#include "fit/calibration/structured_light_adjustment.hpp"
#include "fit/calibration/turntable_alignment.hpp"
#include "fit/geometry/geometry_pipeline.hpp"
#include "fit/geometry/poisson_mesh.hpp"

namespace spax {

struct ObjectGeometryOptions {
  ObjectGeometryOptions() { atlas.pitch_mm = 0; }
  // With markers in view, `spax calibrate`'s adjustment; without, the adjustment to the
  // structured light and (on a turntable of several steps) the turntable's alignment. false
  // trusts the manifest.
  bool calibrate_device = true;
  GeometryOptions geometry;  // `raster` is set false
  double smooth_mm = 1.0;    // each point onto its neighbours' plane within this (0: none)
  bool mesh = true;          // false: stop at the cloud and its normals
  PoissonOptions poisson;
  AtlasOptions atlas;        // pitch_mm ≤ 0 (the default here): the finest camera pixel's footprint (camera_sampling_mm)
  std::function<void(const std::string& stage, double fraction)> progress;
  RankShare share;
};

struct ObjectGeometry {
  Capture capture;  // the device as measured: adjusted, its turntable aligned
  std::optional<DeviceCalibration> device;             // markers in view
  std::optional<StructuredLightAdjustment> adjusted;   // no markers in view
  std::optional<TurntableAlignment> turntable;         // no markers, several turntable steps
  GeometryResult cloud;                                // the pooled points (object frame, mm)
  std::vector<Eigen::Vector3f> normals;                // per point, toward the camera that saw it
  std::optional<PoissonMesh> mesh;
  std::optional<TextureAtlas> atlas;
  double mesh_seconds = 0, atlas_seconds = 0;
};

// InputError (without the manifest's name, which the caller adds) for a device the light
// refuses (fit/calibration), a projector position whose rays met no camera's, a turntable
// capture whose every point is the turntable's top, and what the mesh and atlas refuse.
ObjectGeometry reconstruct_object(const Capture& nominal, const FrameReader& read, const ObjectGeometryOptions& options);

// The finest sampling any camera gives the object: its pixel's footprint at the cloud's centre
// (the distance over the focal length in pixels), clamped to 0.01-10 mm.
double camera_sampling_mm(const Capture& capture, const GeometryResult& cloud);

}  // namespace spax
