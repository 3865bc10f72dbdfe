// A reconstructed object's cloud against its true mesh (the virtual scanner's truth), with the
// DTU benchmark's definitions (Aanæs et al. 2016): accuracy (each point's distance to the truth),
// completeness (the distance from the truth's surface the scanner could measure to the nearest point),
// their mean (the chamfer distance) and the F-score at a threshold.
#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

#include "fit/geometry/triangulation.hpp"
#include "render/device/capture.hpp"
#include "render/surface/triangle_mesh.hpp"

namespace spax {

struct DistanceStats {
  double mean = 0, median = 0, rmse = 0;
  double within = 0;  // the share at or under the threshold
  std::size_t count = 0;
};

struct CloudComparison {
  double threshold_mm = 0.2;
  DistanceStats accuracy;      // reconstruction → truth
  // Accuracy after the similarity (scale, rotation, shift) that fits the reconstruction to the
  // truth best (ICP with Umeyama's closed form): the shape's own error, without the gauge that a
  // device calibrated from its own structured light cannot know (nothing of known size in view).
  DistanceStats accuracy_aligned;
  double aligned_scale = 1, aligned_rotation_deg = 0, aligned_shift_mm = 0;  // that similarity
  DistanceStats completeness;  // measurable truth → reconstruction (distances capped at `cap_mm`)
  DistanceStats completeness_seen;  // the same over all the truth some camera saw
  double chamfer_mm = 0;       // (accuracy.mean + completeness.mean) / 2
  double f_score = 0;          // 2 P R / (P + R), P = accuracy.within, R = completeness.within
  // The truth's surface that structured light can measure (some camera sees it on the side some
  // projector position lights, at the same turntable step), what some camera saw, and all of it.
  double measurable_area_mm2 = 0, seen_area_mm2 = 0, area_mm2 = 0;
  // With normals: the median angle between each point's and the truth's face at its closest
  // point (signed: a normal turned inward counts 180°), and the share within 1°.
  double median_normal_deg = NAN, normals_within_1deg = NAN;
};

// The truth is in the object's frame, as the cloud. Completeness samples the truth's surface at
// `samples` points (area-weighted, seeded), keeps those structured light can measure — at some
// turntable step some camera has the point in its image, in front, not hidden by the truth itself,
// and some projector position lights the same side of it the same way (a point no projector lights
// cannot be triangulated, however well it is seen: DTU's observability mask is likewise what the
// reference scanner itself observed) — and measures each one's distance to the nearest point of
// the cloud, capped at `cap_mm`. `completeness_seen` is the same over what some camera saw.
CloudComparison compare_cloud(const std::vector<SurfacePoint>& cloud, const TriangleMesh& truth, const Capture& capture,
                              const std::vector<Eigen::Vector3f>* normals = nullptr, double threshold_mm = 0.2, std::size_t samples = 200000, double cap_mm = 5);
// A reconstructed mesh the same way: accuracy over `samples` area-weighted points of its surface
// (leaving out faces with an `unseen` vertex: parts closed over, not measured), their normals
// the mesh's smooth ones; completeness to its nearest surface point.
CloudComparison compare_mesh(const TriangleMesh& reconstruction, const std::vector<std::uint8_t>* unseen, const TriangleMesh& truth, const Capture& capture,
                             double threshold_mm = 0.2, std::size_t samples = 200000, double cap_mm = 5);
// `count` area-weighted points of a mesh's surface and their normals (interpolated from the
// vertices' where the mesh has them, else the faces'), seeded; faces with a vertex flagged in
// `skip_vertices` left out.
void surface_samples(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed, std::vector<Vec3>& points, std::vector<Vec3>& normals,
                     const std::vector<std::uint8_t>* skip_vertices = nullptr);

}  // namespace spax
