#include "fit/geometry/cloud_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <Eigen/Geometry>

#include "fit/geometry/point_grid.hpp"
#include "render/device/capture_geometry.hpp"
#include "render/surface/mesh_ray_caster.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

DistanceStats stats_of(std::vector<double> d, double threshold) {
  DistanceStats s;
  s.count = d.size();
  if (d.empty()) return s;
  double sum = 0, sum2 = 0;
  std::size_t within = 0;
  for (double x : d) sum += x, sum2 += x * x, within += x <= threshold;
  s.mean = sum / static_cast<double>(d.size());
  s.rmse = std::sqrt(sum2 / static_cast<double>(d.size()));
  s.within = static_cast<double>(within) / static_cast<double>(d.size());
  const auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  s.median = *mid;
  return s;
}

// ICP with scale: each point paired with its closest point of the truth, then the similarity
// that maps the points onto their pairs best (Umeyama 1991), repeated. On a subset of at most
// 20 000 points; pairs further than 1 mm (points on nothing of the truth) are left out.
struct Similarity {
  double scale = 1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 shift = Vec3::Zero();
  Vec3 operator()(const Vec3& p) const { return scale * (rotation * p) + shift; }
};
Similarity fit_similarity(const std::vector<Vec3>& cloud, const MeshRayCaster& truth) {
  const std::size_t step = std::max<std::size_t>(1, cloud.size() / 20000);
  Similarity total;
  std::vector<Vec3> from, to;
  for (int iteration = 0; iteration < 30; ++iteration) {
    from.clear(), to.clear();
    for (std::size_t i = 0; i < cloud.size(); i += step)
      if (const auto c = truth.closest_point(total(cloud[i]), 1.0)) from.push_back(total(cloud[i])), to.push_back(c->point);
    if (from.size() < 10) break;
    Eigen::Matrix3Xd f(3, from.size()), t(3, to.size());
    for (std::size_t i = 0; i < from.size(); ++i) f.col(static_cast<Eigen::Index>(i)) = from[i], t.col(static_cast<Eigen::Index>(i)) = to[i];
    const Eigen::Matrix4d m = Eigen::umeyama(f, t, true);
    Similarity step_fit;
    step_fit.scale = m.block<3, 1>(0, 0).norm();
    step_fit.rotation = m.block<3, 3>(0, 0) / step_fit.scale;
    step_fit.shift = m.block<3, 1>(0, 3);
    total = {step_fit.scale * total.scale, step_fit.rotation * total.rotation, step_fit.scale * step_fit.rotation * total.shift + step_fit.shift};
    if (std::abs(step_fit.scale - 1) < 1e-9 && step_fit.shift.norm() < 1e-7) break;
  }
  return total;
}

}  // namespace

namespace {

// The comparison of reconstruction points (with normals, if given) against the truth, with the
// seen truth's distance to the reconstruction from `distance_to_reconstruction`.
CloudComparison compare_points(const std::vector<Vec3>& cloud, const std::vector<Eigen::Vector3f>* normals,
                               const std::function<double(const Vec3&)>& distance_to_reconstruction, const TriangleMesh& truth, const Capture& capture,
                               double threshold, std::size_t samples, double cap) {
  if (cloud.empty()) throw InputError("comparison: the reconstruction has no points");
  if (normals && normals->size() != cloud.size()) throw InputError("comparison: " + std::to_string(normals->size()) + " normals for " + std::to_string(cloud.size()) + " points");
  validate_mesh(truth, "the true mesh");
  const MeshRayCaster caster(truth);
  CloudComparison out;
  out.threshold_mm = threshold;
  // Accuracy: every point's distance to the truth, and its normal's angle to the truth's there.
  std::vector<double> accuracy(cloud.size()), angle(normals ? cloud.size() : 0);
  parallel_for(cloud.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto c = caster.closest_point(cloud[i], 1e3);
      accuracy[i] = c ? c->distance : 1e3;
      if (!normals) continue;
      if (!c) {
        angle[i] = 180;
        continue;
      }
      const auto& f = truth.faces[c->face];
      const Vec3 n = (truth.positions[f[1]] - truth.positions[f[0]]).cast<double>().cross((truth.positions[f[2]] - truth.positions[f[0]]).cast<double>()).normalized();
      angle[i] = std::acos(std::clamp(n.dot((*normals)[i].cast<double>()), -1.0, 1.0)) * 180 / M_PI;
    }
  });
  out.accuracy = stats_of(accuracy, threshold);
  {
    const Similarity fit = fit_similarity(cloud, caster);
    std::vector<double> aligned(cloud.size());
    parallel_for(cloud.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const auto c = caster.closest_point(fit(cloud[i]), 1e3);
        aligned[i] = c ? c->distance : 1e3;
      }
    });
    out.accuracy_aligned = stats_of(aligned, threshold);
    out.aligned_scale = fit.scale, out.aligned_rotation_deg = Eigen::AngleAxisd(fit.rotation).angle() * 180 / M_PI;
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : cloud) centre += p / static_cast<double>(cloud.size());
    out.aligned_shift_mm = (fit(centre) - centre).norm();  // how far the cloud's centre moves
  }
  if (normals) {
    const DistanceStats a = stats_of(angle, 1.0);
    out.median_normal_deg = a.median, out.normals_within_1deg = a.within;
  }
  // Completeness: area-weighted samples of the truth, over what structured light can measure.
  out.area_mm2 = truth.surface_area();
  std::vector<Vec3> points, sample_normals;
  surface_samples(truth, samples, 17, points, sample_normals);
  const double epsilon = 1e-4 * std::sqrt(out.area_mm2);
  // Whether a viewer (a camera, or the projector as one) at a step has the point in its image,
  // in front, unhidden by the truth; faces are two-sided to the scanner, as to the renderer, so
  // the side is the viewer's, returned as +1 or −1 along the sample's normal (0: not seen).
  auto sees = [&](const CaptureCamera& viewer, const StepFrame& frame, std::size_t i) -> int {
    const auto pixel = project_to_camera(viewer, points[i], frame);
    if (!pixel || pixel->x() < 0 || pixel->y() < 0 || pixel->x() > viewer.width || pixel->y() > viewer.height) return 0;
    const Vec3 to = frame.point(viewer.pose.translation) - points[i];
    const double d = to.norm();
    const int side = sample_normals[i].dot(to) >= 0 ? 1 : -1;
    return caster.occluded({points[i] + side * epsilon * sample_normals[i], to / d}, 0, d) ? 0 : side;
  };
  std::vector<CaptureCamera> projectors;  // each projector position as a viewer
  if (capture.projector)
    for (std::uint32_t k = 0; k <= capture.projector->positions.size(); ++k) {
      CaptureCamera p;
      p.width = capture.projector->width, p.height = capture.projector->height, p.focal_px = capture.projector->focal_px;
      p.cx = capture.projector->cx, p.cy = capture.projector->cy, p.pose = projector_pose(capture, k);
      projectors.push_back(p);
    }
  std::vector<std::uint8_t> seen_flag(points.size(), 0), lit_flag(points.size(), 0);
  parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      for (std::uint32_t step = 0; step < capture.turntable_deg.size() && !lit_flag[i]; ++step) {
        const StepFrame frame = step_frame(capture, step);
        int camera_sides = 0;  // bit 0: some camera sees the +normal side, bit 1: the − side
        for (const CaptureCamera& cam : capture.cameras)
          if (const int side = sees(cam, frame, i)) camera_sides |= side > 0 ? 1 : 2;
        if (camera_sides) seen_flag[i] = 1;
        for (const CaptureCamera& p : projectors)
          if (const int side = camera_sides ? sees(p, frame, i) : 0; side && (camera_sides & (side > 0 ? 1 : 2))) {
            lit_flag[i] = 1;
            break;
          }
      }
  });
  std::vector<std::size_t> seen_samples, measurable_samples;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (seen_flag[i]) seen_samples.push_back(i);
    if (lit_flag[i] || (seen_flag[i] && projectors.empty())) measurable_samples.push_back(i);
  }
  const double per_sample = out.area_mm2 / static_cast<double>(std::max<std::size_t>(points.size(), 1));
  out.seen_area_mm2 = per_sample * static_cast<double>(seen_samples.size());
  out.measurable_area_mm2 = per_sample * static_cast<double>(measurable_samples.size());
  std::vector<double> distance(points.size(), cap);
  parallel_for(seen_samples.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) distance[seen_samples[k]] = std::min(distance_to_reconstruction(points[seen_samples[k]]), cap);
  });
  auto over = [&](const std::vector<std::size_t>& which) {
    std::vector<double> d;
    for (std::size_t i : which) d.push_back(distance[i]);
    return stats_of(d, threshold);
  };
  out.completeness = over(measurable_samples);
  out.completeness_seen = over(seen_samples);
  out.chamfer_mm = 0.5 * (out.accuracy.mean + out.completeness.mean);
  const double p = out.accuracy.within, r = out.completeness.within;
  out.f_score = p + r > 0 ? 2 * p * r / (p + r) : 0;
  return out;
}

}  // namespace

void surface_samples(const TriangleMesh& mesh, std::size_t count, std::uint64_t seed, std::vector<Vec3>& points, std::vector<Vec3>& normals,
                     const std::vector<std::uint8_t>* skip_vertices) {
  std::vector<double> cumulative(mesh.faces.size());
  double area = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    bool skip = false;
    if (skip_vertices)
      for (std::uint32_t v : mesh.faces[f]) skip = skip || (*skip_vertices)[v];
    cumulative[f] = area += skip ? 0.0 : mesh.face_area(f);
  }
  points.clear(), normals.clear();
  if (!(area > 0)) return;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t f = static_cast<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), u(rng) * area) - cumulative.begin());
    const auto& t = mesh.faces[std::min(f, mesh.faces.size() - 1)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3 p0 = mesh.positions[t[0]].cast<double>(), p1 = mesh.positions[t[1]].cast<double>(), p2 = mesh.positions[t[2]].cast<double>();
    points.push_back(p0 + a * (p1 - p0) + b * (p2 - p0));
    // The smooth normal a renderer shades with where the mesh has one, else the face's.
    normals.push_back(mesh.normals.empty() ? Vec3((p1 - p0).cross(p2 - p0).normalized()) : Vec3(interpolate(mesh.normals, t, a, b).cast<double>().normalized()));
  }
}

CloudComparison compare_cloud(const std::vector<SurfacePoint>& cloud, const TriangleMesh& truth, const Capture& capture, const std::vector<Eigen::Vector3f>* normals,
                              double threshold, std::size_t samples, double cap) {
  std::vector<Vec3> positions;
  positions.reserve(cloud.size());
  for (const SurfacePoint& p : cloud) positions.push_back(p.position);
  // Cells about the cloud's spacing over the truth's surface: a few points each, however sparse.
  const PointGrid grid(positions, std::max(threshold, std::sqrt(truth.surface_area() / static_cast<double>(std::max<std::size_t>(cloud.size(), 1)))));
  return compare_points(positions, normals, [&](const Vec3& q) { return grid.nearest(q, cap); }, truth, capture, threshold, samples, cap);
}

CloudComparison compare_mesh(const TriangleMesh& reconstruction, const std::vector<std::uint8_t>* unseen, const TriangleMesh& truth, const Capture& capture,
                             double threshold, std::size_t samples, double cap) {
  validate_mesh(reconstruction, "the reconstructed mesh");
  std::vector<Vec3> points, normals;
  surface_samples(reconstruction, samples, 29, points, normals, unseen);
  std::vector<Eigen::Vector3f> normals_f;
  for (const Vec3& n : normals) normals_f.push_back(n.cast<float>());
  const MeshRayCaster caster(reconstruction);
  return compare_points(points, &normals_f, [&](const Vec3& q) {
    const auto c = caster.closest_point(q, cap);
    return c ? c->distance : cap;
  }, truth, capture, threshold, samples, cap);
}

}  // namespace spax
