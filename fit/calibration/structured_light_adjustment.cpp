#include "fit/calibration/structured_light_adjustment.hpp"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include "fit/calibration/adjustment_terms.hpp"
#include "fit/geometry/geometry_pipeline.hpp"
#include "render/device/capture_geometry.hpp"
#include "spectral/error.hpp"

namespace spax {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct ReprojectionError {
  Eigen::Vector2d pixel;
  template <typename T>
  bool operator()(const T* intrinsics, const T* rotation, const T* centre, const T* point, T* residual) const {
    T p[2];
    if (!project_point(intrinsics, rotation, centre, point, p)) return false;
    residual[0] = p[0] - pixel.x(), residual[1] = p[1] - pixel.y();
    return true;
  }
};

struct Observation {
  std::uint32_t camera;
  Eigen::Vector2d pixel;  // centres at +0.5
};

double seconds_since(std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); }

}  // namespace

// The affine map from a 3×3 neighbourhood's pixel offsets to its codewords (least squares on the
// fixed design, so closed form), inverted inside the centre pixel's footprint.
std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> projector_grid_in_view(const DecodedView& d, std::uint32_t width, std::uint32_t height, std::uint32_t stride,
                                                                              std::uint32_t grid_columns, std::uint32_t grid_rows, double max_fit) {
  std::vector<std::pair<std::uint32_t, Eigen::Vector2d>> out;
  std::set<std::uint32_t> found;
  for (std::uint32_t y = 1; y + 1 < height; ++y)
    for (std::uint32_t x = 1; x + 1 < width; ++x) {
      Eigen::Vector2d p[3][3];
      bool all = true;
      for (int dy = -1; dy <= 1 && all; ++dy)
        for (int dx = -1; dx <= 1 && all; ++dx) {
          const std::size_t i = std::size_t(y + dy) * width + (x + dx);
          all = d.state[i] == kDecoded;
          p[dy + 1][dx + 1] = Eigen::Vector2d(d.column[i] + 0.5, d.row[i] + 0.5);
        }
      if (!all) continue;
      Eigen::Vector2d mean = Eigen::Vector2d::Zero(), gx = Eigen::Vector2d::Zero(), gy = Eigen::Vector2d::Zero();
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) mean += p[dy + 1][dx + 1] / 9.0, gx += dx * p[dy + 1][dx + 1] / 6.0, gy += dy * p[dy + 1][dx + 1] / 6.0;
      double misfit = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) misfit += (p[dy + 1][dx + 1] - mean - dx * gx - dy * gy).squaredNorm();
      if (std::sqrt(misfit / 9.0) > max_fit) continue;
      Eigen::Matrix2d j;
      j << gx, gy;
      const double det = j.determinant();
      if (!(std::abs(det) > 1e-6)) continue;
      const Eigen::Matrix2d inverse = j.inverse();
      // The centre pixel's footprint in the projector: mean + J·[−½, ½]².
      const Eigen::Vector2d half = 0.5 * (gx.cwiseAbs() + gy.cwiseAbs());
      const double c0 = std::ceil((mean.x() - half.x()) / stride - 0.5), c1 = std::floor((mean.x() + half.x()) / stride - 0.5);
      const double r0 = std::ceil((mean.y() - half.y()) / stride - 0.5), r1 = std::floor((mean.y() + half.y()) / stride - 0.5);
      for (double r = std::max(r0, 0.0); r <= std::min(r1, grid_rows - 1.0); ++r)
        for (double c = std::max(c0, 0.0); c <= std::min(c1, grid_columns - 1.0); ++c) {
          const Eigen::Vector2d q((c + 0.5) * stride, (r + 0.5) * stride);
          const Eigen::Vector2d offset = inverse * (q - mean);
          if (std::abs(offset.x()) > 0.5 || std::abs(offset.y()) > 0.5) continue;
          const std::uint32_t g = static_cast<std::uint32_t>(r) * grid_columns + static_cast<std::uint32_t>(c);
          if (!found.insert(g).second) continue;  // neighbouring footprints overlap by the maps' misfit
          out.push_back({g, Eigen::Vector2d(x + 0.5, y + 0.5) + offset});
        }
    }
  return out;
}

// Ceres logs every Levenberg–Marquardt step it rejects for an ill-conditioned Schur complement
// (along the gauge, on a device the nominal already fits) as a warning; retrying with more
// damping is the expected path, not news for a user. Errors still show.
struct QuietCeres {
  int saved = FLAGS_minloglevel;
  QuietCeres() { FLAGS_minloglevel = google::GLOG_ERROR; }
  ~QuietCeres() { FLAGS_minloglevel = saved; }
  QuietCeres(const QuietCeres&) = delete;
  QuietCeres& operator=(const QuietCeres&) = delete;
};

StructuredLightAdjustment adjust_to_structured_light(const Capture& nominal, const FrameReader& read, const StructuredLightAdjustmentOptions& o) {
  if (!nominal.projector) throw InputError("device adjustment: the capture has no projector, so there is no structured light to calibrate from");
  const DeviceTolerance& tol = o.tolerance;
  if (!(tol.position_mm > 0 && tol.rotation_deg > 0 && tol.intrinsics > 0))
    throw InputError("device adjustment: the device's tolerance must be above 0 in every part (it is the priors' σ)");
  auto report = [&](double f) {
    if (o.progress) o.progress(f);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const CaptureProjector& pr = *nominal.projector;
  const std::uint32_t positions = static_cast<std::uint32_t>(pr.positions.size() + 1);
  const std::uint32_t stride = std::max<std::uint32_t>(
      1, static_cast<std::uint32_t>(std::lround(std::sqrt(double(pr.width) * pr.height / static_cast<double>(std::max<std::size_t>(o.grid_points, 1))))));
  const std::uint32_t grid_columns = pr.width / stride, grid_rows = pr.height / stride;

  // 1. Every view decoded, the grid found in it; points keyed by (step, position, grid point).
  std::set<std::tuple<std::string, std::uint32_t, std::uint32_t>> views;
  for (const CaptureFrame& f : nominal.frames)
    if (f.pattern >= 0) views.insert({f.camera, f.step, f.projector_position});
  if (views.empty()) throw InputError("device adjustment: the capture has no pattern frames");
  std::map<std::string, std::uint32_t> camera_index;
  for (std::size_t i = 0; i < nominal.cameras.size(); ++i) camera_index[nominal.cameras[i].id] = static_cast<std::uint32_t>(i);
  std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>, std::vector<Observation>> seen;
  std::size_t done = 0;
  for (const auto& [camera, step, position] : views) {
    const CaptureCamera& cam = capture_item(nominal.cameras, camera, "camera");
    const DecodedView d = decode_view(nominal, read, camera, step, o.decode, position);
    for (const auto& [g, pixel] : projector_grid_in_view(d, cam.width, cam.height, stride, grid_columns, grid_rows, o.max_fit_px))
      seen[{step, position, g}].push_back({camera_index.at(camera), pixel});
    report(0.6 * static_cast<double>(++done) / static_cast<double>(views.size()));
  }
  StructuredLightAdjustment out;
  out.decode_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();

  // 2. The parameter blocks at the nominal device; each point where its rays meet best.
  std::vector<Optic> cameras;
  for (const CaptureCamera& c : nominal.cameras) cameras.push_back(optic_of(c.focal_px, c.cx, c.cy, c.k1, c.k2, c.pose));
  // The projector's positions: one lens (intrinsics), a pose each.
  std::vector<Optic> projector;
  for (std::uint32_t k = 0; k < positions; ++k) projector.push_back(optic_of(pr.focal_px, pr.cx, pr.cy, 0, 0, projector_pose(nominal, k)));
  double* lens = projector[0].intrinsics;
  struct Point {
    std::uint32_t position;
    Eigen::Vector2d q;
    std::vector<Observation> cameras;
    double xyz[3];
  };
  std::vector<Point> points;
  for (auto& [key, observations] : seen) {
    const auto [step, position, g] = key;
    const Eigen::Vector2d q((g % grid_columns + 0.5) * stride, (g / grid_columns + 0.5) * stride);
    const Pose& pp = projector_pose(nominal, position);
    // Σ (I − d dᵀ)(X − o) = 0 over the projector's ray and every camera's.
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    auto add_ray = [&](const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
      const Eigen::Matrix3d m = Eigen::Matrix3d::Identity() - direction * direction.transpose();
      a += m, b += m * origin;
    };
    add_ray(pp.translation, (pp.rotation * Eigen::Vector3d((q.x() - pr.cx) / pr.focal_px, (q.y() - pr.cy) / pr.focal_px, 1)).normalized());
    for (const Observation& ob : observations) {
      const PixelRay ray = camera_ray(nominal.cameras[ob.camera], ob.pixel.x(), ob.pixel.y(), StepFrame{});
      add_ray(ray.origin, ray.direction);
    }
    const Eigen::Vector3d x = a.ldlt().solve(b);
    if (!x.allFinite()) continue;
    // In front of the projector and of every camera that keeps it (Ceres cannot start behind one).
    auto in_front = [&](const Pose& pose) { return (pose.rotation.transpose() * (x - pose.translation)).z() > 0; };
    if (!in_front(pp)) continue;
    std::erase_if(observations, [&](const Observation& ob) { return !in_front(nominal.cameras[ob.camera].pose); });
    if (observations.empty()) continue;
    Point p{position, q, std::move(observations), {x.x(), x.y(), x.z()}};
    points.push_back(std::move(p));
  }

  // 3. The problem: every observation, the priors.
  ceres::Problem problem;
  std::vector<ceres::ResidualBlockId> camera_blocks, projector_blocks;  // projector_blocks[i]: point i's
  std::vector<std::pair<std::size_t, std::size_t>> block_of;  // (point, observation) per camera block
  auto add_camera_term = [&](std::size_t i, std::size_t j) {
    Point& p = points[i];
    Optic& c = cameras[p.cameras[j].camera];
    auto* cost = new ceres::AutoDiffCostFunction<ReprojectionError, 2, 5, 3, 3, 3>(new ReprojectionError{p.cameras[j].pixel});
    camera_blocks.push_back(problem.AddResidualBlock(cost, new ceres::HuberLoss(1.0), c.intrinsics, c.rotation, c.centre, p.xyz));
    block_of.push_back({i, j});
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    Point& p = points[i];
    Optic& pj = projector[p.position];
    auto* cost = new ceres::AutoDiffCostFunction<ReprojectionError, 2, 5, 3, 3, 3>(new ReprojectionError{p.q});
    projector_blocks.push_back(problem.AddResidualBlock(cost, new ceres::HuberLoss(1.0), lens, pj.rotation, pj.centre, p.xyz));
    for (std::size_t j = 0; j < p.cameras.size(); ++j) add_camera_term(i, j);
  }
  // The projector has no distortion in the model.
  if (problem.HasParameterBlock(lens)) problem.SetManifold(lens, new ceres::SubsetManifold(5, {3, 4}));

  // Views that do not overlap: cameras and projector positions joined where they share points.
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> shared;  // (camera, position) → points
    for (const Point& p : points)
      for (const Observation& ob : p.cameras) ++shared[{ob.camera, p.position}];
    const std::size_t n = nominal.cameras.size() + positions;
    std::vector<std::size_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::set<std::size_t> used;
    for (const auto& [pair, count] : shared)
      if (count >= o.min_shared) {
        const std::size_t a = pair.first, b = nominal.cameras.size() + pair.second;
        parent[root(a)] = root(b), used.insert(a), used.insert(b);
      }
    std::map<std::size_t, std::vector<std::string>> groups;
    for (std::size_t i : used)
      groups[root(i)].push_back(i < nominal.cameras.size() ? "camera " + nominal.cameras[i].id : "projector position " + std::to_string(i - nominal.cameras.size()));
    if (groups.empty())
      throw InputError("device adjustment: no camera found " + std::to_string(o.min_shared) + " of the projector's grid points in any view (nothing lit where the cameras look?)");
    if (groups.size() > 1) {
      std::string list;
      for (const auto& [r, names] : groups) {
        std::string g;
        for (const std::string& name : names) g += (g.empty() ? "" : ", ") + name;
        list += (list.empty() ? "" : "; ") + std::string("{") + g + "}";
      }
      throw InputError("device adjustment: the views do not overlap: " + std::to_string(groups.size()) +
                       " groups of cameras and projector positions share no surface with each other (" + list + "), so no one geometry joins them");
    }
  }

  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const CaptureCamera& c = nominal.cameras[i];
    if (problem.HasParameterBlock(cameras[i].rotation))
      add_tolerance_priors(problem, cameras[i], c.pose, {c.focal_px, c.cx, c.cy, c.k1, c.k2}, c.width, tol, o.distortion_prior);
  }
  for (std::uint32_t k = 0; k < positions; ++k)
    if (problem.HasParameterBlock(projector[k].rotation)) add_tolerance_priors(problem, projector[k], projector_pose(nominal, k), {}, pr.width, tol, 1);
  if (problem.HasParameterBlock(lens)) add_intrinsics_prior(problem, lens, {pr.focal_px, pr.cx, pr.cy, 0, 0}, pr.width, tol, 1);

  const QuietCeres quiet;
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = 100;
  so.function_tolerance = 1e-10, so.parameter_tolerance = 1e-10;
  so.num_threads = 1;  // its sums in one order: the same device on every machine
  ceres::Solver::Summary summary;
  // The points alone under the nominal device: its error, and a start near the adjusted points.
  std::vector<double*> device_blocks;
  for (Optic& c : cameras)
    if (problem.HasParameterBlock(c.rotation)) device_blocks.insert(device_blocks.end(), {c.intrinsics, c.rotation, c.centre});
  for (Optic& p : projector)
    if (problem.HasParameterBlock(p.rotation)) device_blocks.insert(device_blocks.end(), {p.rotation, p.centre});
  if (problem.HasParameterBlock(lens)) device_blocks.push_back(lens);
  for (double* b : device_blocks) problem.SetParameterBlockConstant(b);
  ceres::Solve(so, &problem, &summary);
  out.rms_nominal_px = residual_rms(problem, camera_blocks);
  for (double* b : device_blocks) problem.SetParameterBlockVariable(b);
  auto solve = [&]() {
    ceres::Solve(so, &problem, &summary);
    out.iterations += static_cast<int>(summary.iterations.size());
    if (summary.termination_type == ceres::FAILURE || !std::isfinite(summary.final_cost))
      throw InputError("device adjustment: the bundle adjustment failed (" + summary.message + ")");
  };
  solve();
  // Observations far off after the first solve are decoding errors or mixed pixels: dropped.
  std::vector<std::pair<std::size_t, std::size_t>> block_of_kept;
  {
    const std::vector<double> r = plain_residuals(problem, camera_blocks);
    std::vector<ceres::ResidualBlockId> kept;
    for (std::size_t i = 0; i < camera_blocks.size(); ++i) {
      if (std::hypot(r[2 * i], r[2 * i + 1]) > o.max_residual_px) problem.RemoveResidualBlock(camera_blocks[i]), ++out.dropped;
      else kept.push_back(camera_blocks[i]), block_of_kept.push_back(block_of[i]);
    }
    camera_blocks = std::move(kept);
    if (out.dropped > 0) solve();
  }
  out.rms_px = residual_rms(problem, camera_blocks);
  out.observations = camera_blocks.size();
  out.points = points.size();
  for (const Point& p : points) out.multi_camera_points += p.cameras.size() >= 2;
  // The manifest's geometry kept when it already explains the light as well (within
  // `keep_nominal_ratio` of the adjusted error): the adjustment would then only fit the
  // observations' noise and bias along what the data cannot see (the gauge, focal length against
  // the object's size), which moved an exact dome's vase 0.15 mm.
  if (out.rms_nominal_px <= o.keep_nominal_ratio * out.rms_px) {
    out.kept_nominal = true;
    out.capture = nominal;
    out.change = device_difference(nominal, nominal);
    out.adjustment_s = seconds_since(t1);
    report(1.0);
    return out;
  }

  // An optic whose observations stay far off after the adjustment: the device is not this model
  // (a pose in the manifest further from the truth than the priors let the adjustment go).
  {
    std::vector<ceres::ResidualBlockId> blocks = camera_blocks;
    blocks.insert(blocks.end(), projector_blocks.begin(), projector_blocks.end());
    const std::vector<double> r = plain_residuals(problem, blocks);
    std::map<std::string, std::pair<double, std::size_t>> by_optic;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const std::string name = i < camera_blocks.size() ? "camera " + nominal.cameras[points[block_of_kept[i].first].cameras[block_of_kept[i].second].camera].id
                                                         : "projector position " + std::to_string(points[i - camera_blocks.size()].position);
      auto& [sum, count] = by_optic[name];
      sum += r[2 * i] * r[2 * i] + r[2 * i + 1] * r[2 * i + 1], ++count;
    }
    for (const auto& [name, sc] : by_optic)
      if (const double e = std::sqrt(sc.first / (2.0 * static_cast<double>(sc.second))); e > o.max_optic_rms_px)
        throw InputError("device adjustment: " + name + ": its points stay " + format_number(e) + " px RMS from where the adjusted device puts them (at most " +
                         format_number(o.max_optic_rms_px) + "): is its pose in the manifest where it stood?");
  }

  out.adjustment_s = seconds_since(t1);
  report(1.0);
  // An optic the light puts far from its nominal pose: not a tolerance but another device (the
  // one that moved furthest named: a wrong pose drags its neighbours along).
  {
    std::string worst;
    double worst_excess = 1, worst_mm = 0, worst_deg = 0;
    auto check_moved = [&](const std::string& name, const Optic& optic, const Pose& pose) {
      const Pose adjusted = pose_of(optic);
      const double moved = (adjusted.translation - pose.translation).norm();
      const double turned = Eigen::AngleAxisd(adjusted.rotation.transpose() * pose.rotation).angle() / kDeg;
      const double excess = std::max(moved / o.max_change_mm, turned / o.max_change_deg);
      if (excess > worst_excess) worst = name, worst_excess = excess, worst_mm = moved, worst_deg = turned;
    };
    for (std::size_t i = 0; i < cameras.size(); ++i) check_moved("camera " + nominal.cameras[i].id, cameras[i], nominal.cameras[i].pose);
    for (std::uint32_t k = 0; k < positions; ++k) check_moved("projector position " + std::to_string(k), projector[k], projector_pose(nominal, k));
    if (!worst.empty())
      throw InputError("device adjustment: " + worst + ": its structured light puts it " + format_number(worst_mm) + " mm and " + format_number(worst_deg) +
                       "° from the manifest's pose (at most " + format_number(o.max_change_mm) + " mm and " + format_number(o.max_change_deg) +
                       "° can be recovered): is its pose in the manifest where it stood?");
  }

  // 4. The gauge: the similarity the data cannot see, fixed where the nominal device puts it —
  // the one that maps the adjusted optics' centres onto the nominal ones best (Umeyama 1991),
  // applied to every optic (the images, and so the residuals, do not change). The priors alone
  // hold it only loosely: on an exact device it drifted 0.14 mm.
  {
    std::vector<std::pair<Optic*, Eigen::Vector3d>> placed;  // adjusted optic, nominal centre
    for (std::size_t i = 0; i < cameras.size(); ++i)
      if (problem.HasParameterBlock(cameras[i].rotation)) placed.push_back({&cameras[i], nominal.cameras[i].pose.translation});
    for (std::uint32_t k = 0; k < positions; ++k)
      if (problem.HasParameterBlock(projector[k].rotation)) placed.push_back({&projector[k], projector_pose(nominal, k).translation});
    if (placed.size() >= 3) {
      Eigen::Matrix3Xd from(3, placed.size()), to(3, placed.size());
      for (std::size_t i = 0; i < placed.size(); ++i)
        from.col(static_cast<Eigen::Index>(i)) = Eigen::Vector3d(placed[i].first->centre[0], placed[i].first->centre[1], placed[i].first->centre[2]),
        to.col(static_cast<Eigen::Index>(i)) = placed[i].second;
      const Eigen::Matrix4d t = Eigen::umeyama(from, to, true);
      const double scale = t.block<3, 1>(0, 0).norm();
      const Eigen::Matrix3d rotation = t.block<3, 3>(0, 0) / scale;
      std::vector<Optic*> all;
      for (Optic& c : cameras) all.push_back(&c);
      for (Optic& p : projector) all.push_back(&p);
      for (Optic* optic : all) {
        Pose pose = pose_of(*optic);
        pose.translation = scale * rotation * pose.translation + t.block<3, 1>(0, 3);
        pose.rotation = rotation * pose.rotation;
        const Optic moved = optic_of(0, 0, 0, 0, 0, pose);
        std::copy(moved.rotation, moved.rotation + 3, optic->rotation), std::copy(moved.centre, moved.centre + 3, optic->centre);
      }
    }
  }

  // 5. The adjusted device.
  out.capture = nominal;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    CaptureCamera& cam = out.capture.cameras[i];
    const Optic& c = cameras[i];
    cam.focal_px = c.intrinsics[0], cam.cx = c.intrinsics[1], cam.cy = c.intrinsics[2], cam.k1 = c.intrinsics[3], cam.k2 = c.intrinsics[4];
    cam.pose = pose_of(c);
  }
  CaptureProjector& p = *out.capture.projector;
  p.focal_px = lens[0], p.cx = lens[1], p.cy = lens[2];
  for (std::uint32_t k = 0; k < positions; ++k) (k == 0 ? p.pose : p.positions[k - 1]) = pose_of(projector[k]);
  out.change = device_difference(nominal, out.capture);
  return out;
}

}  // namespace spax
