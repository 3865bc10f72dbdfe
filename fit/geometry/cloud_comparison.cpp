#include "fit/geometry/cloud_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <random>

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

}  // namespace

CloudComparison compare_cloud(const std::vector<SurfacePoint>& cloud, const TriangleMesh& truth, const Capture& capture,
                              const std::vector<Eigen::Vector3f>* normals, double threshold, std::size_t samples, double cap) {
  if (normals && normals->size() != cloud.size()) throw InputError("cloud comparison: " + std::to_string(normals->size()) + " normals for " + std::to_string(cloud.size()) + " points");
  if (cloud.empty()) throw InputError("cloud comparison: the reconstruction has no points");
  validate_mesh(truth, "the true mesh");
  const MeshRayCaster caster(truth);
  CloudComparison out;
  out.threshold_mm = threshold;
  // Accuracy: every point's distance to the truth.
  std::vector<double> accuracy(cloud.size()), angle(normals ? cloud.size() : 0);
  parallel_for(cloud.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto c = caster.closest_point(cloud[i].position, 1e3);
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
  if (normals) {
    const DistanceStats a = stats_of(angle, 1.0);
    out.median_normal_deg = a.median, out.normals_within_1deg = a.within;
  }

  // Completeness: area-weighted samples of the truth, those some camera sees.
  std::vector<double> cumulative(truth.faces.size());
  double area = 0;
  for (std::size_t f = 0; f < truth.faces.size(); ++f) cumulative[f] = area += truth.face_area(f);
  out.area_mm2 = area;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  struct Sample {
    Vec3 p, n;
  };
  std::vector<Sample> points(samples);
  for (Sample& s : points) {
    const std::size_t f = static_cast<std::size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * area) - cumulative.begin());
    const auto& t = truth.faces[std::min(f, truth.faces.size() - 1)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Vec3 p0 = truth.positions[t[0]].cast<double>(), p1 = truth.positions[t[1]].cast<double>(), p2 = truth.positions[t[2]].cast<double>();
    s.p = p0 + a * (p1 - p0) + b * (p2 - p0);
    s.n = (p1 - p0).cross(p2 - p0).normalized();
  }
  // Camera centres in the object's frame at every turntable step.
  std::vector<Vec3> eyes;
  for (std::uint32_t step = 0; step < capture.turntable_deg.size(); ++step)
    for (const CaptureCamera& cam : capture.cameras) eyes.push_back(step_frame(capture, step).point(cam.pose.translation));
  const double epsilon = 1e-4 * std::sqrt(area);
  std::vector<double> completeness(points.size(), -1);
  parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Sample& s = points[i];
      bool seen = false;
      for (const Vec3& eye : eyes) {
        const Vec3 to = eye - s.p;
        const double d = to.norm();
        // Faces are two-sided to the scanner, as to the renderer: the side facing the camera.
        const Vec3 n = s.n.dot(to) >= 0 ? s.n : Vec3(-s.n);
        if (!caster.occluded({s.p + epsilon * n, to / d}, 0, d)) {
          seen = true;
          break;
        }
      }
      if (seen) completeness[i] = 0;
    }
  });
  std::vector<Vec3> positions;
  positions.reserve(cloud.size());
  for (const SurfacePoint& p : cloud) positions.push_back(p.position);
  std::size_t seen_count = 0;
  for (double c : completeness) seen_count += c >= 0;
  out.seen_area_mm2 = area * static_cast<double>(seen_count) / static_cast<double>(std::max<std::size_t>(points.size(), 1));
  // Cells about the cloud's spacing on the seen surface: a few points each, however sparse.
  const PointGrid grid(positions, std::max(threshold, std::sqrt(out.seen_area_mm2 / static_cast<double>(cloud.size()))));
  std::vector<double> seen(seen_count);
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (completeness[i] >= 0) which.push_back(i);
  parallel_for(which.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) seen[k] = grid.nearest(points[which[k]].p, cap);
  });
  out.completeness = stats_of(seen, threshold);
  out.chamfer_mm = 0.5 * (out.accuracy.mean + out.completeness.mean);
  const double p = out.accuracy.within, r = out.completeness.within;
  out.f_score = p + r > 0 ? 2 * p * r / (p + r) : 0;
  return out;
}

}  // namespace spax
