// The sample store of a whole object: every calibrated lit frame projected onto the texels of the
// reconstructed mesh's texture atlas, with visibility (the camera sees the texel's point) and
// shadowing (the light reaches it) by rays against the mesh (Embree), and directions in each
// texel's own frame (the mesh's normal, its tangent field), so that the flat fit runs on it
// unchanged and writes tangent-space normal and anisotropy maps.
#pragma once
#include <functional>
#include <vector>

#include "fit/atlas/texture_atlas.hpp"
#include "fit/samples/sample_store.hpp"
#include "render/brdf/local_frame.hpp"
#include "render/surface/mesh_ray_caster.hpp"

namespace spax {

// Per atlas texel, where it lies on the mesh and the frame it is fitted and rendered in: the
// interpolated smooth normal and the tangent field projected onto its plane, as ObjectSurface
// frames a hit (so a fitted normal map means the same to the renderer). Texels on no face
// (gutters, unused space) have `on_surface` false.
struct AtlasSurface {
  std::size_t width = 0, height = 0;
  double pitch_mm = 0;
  std::vector<Eigen::Vector3d> point;
  std::vector<LocalFrame> frame;
  std::vector<char> on_surface;
};
// The atlas mesh must have normals and tangents.
AtlasSurface atlas_surface(const TextureAtlas& atlas);
// The same for a mesh whose UVs lay out width × height texels of `pitch_mm` (a scanned object's).
AtlasSurface atlas_surface(const TriangleMesh& mesh, std::size_t width, std::size_t height, double pitch_mm);

struct ObjectSampleOptions {
  // The reconstructed surface is off the true one by its noise: rays toward a light start this far
  // above the texel (along its normal), so the surface's own bumps do not block it, and a camera's
  // ray must meet the mesh this close to the texel; ≤ 0: half a texel.
  double depth_tolerance_mm = 0;
  // A sample mixes what the camera's pixels see around the point: it is kept only when four points
  // this far from it in its tangent plane (for a camera, stretched by 1 / cos θo along the view's
  // azimuth) are lit, and seen on this part of the surface, too (an occlusion, shadow or
  // silhouette edge within the reach of its pixels leaves it out); ≤ 0: 1.5 texels (the 2 × 2
  // pixels a sample reads reach 1.5 pixels, and the atlas's texel defaults to a camera pixel's
  // footprint).
  double margin_mm = 0;
  double facing = 0.1;  // the steepest cos θ to the texel's normal kept, for the camera and the light
};

// Atlas rows [row_begin, row_end) become the store's texels (texel 0 is atlas texel (0, row_begin));
// visibility comes from the whole mesh. `use` selects frames as build_sample_store's does.
// Directions (ωi, ωo) are in each texel's frame: x the tangent, z the normal.
SampleStore build_object_sample_store(const Capture& capture, const CaptureCalibration& calibration, const MeshRayCaster& mesh, const AtlasSurface& surface,
                                      const std::function<bool(const CalibratedFrame&)>& use = {}, std::size_t row_begin = 0,
                                      std::size_t row_end = static_cast<std::size_t>(-1), const ObjectSampleOptions& options = {});

}  // namespace spax
