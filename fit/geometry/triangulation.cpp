#include "fit/geometry/triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

#include "render/device/capture_geometry.hpp"
#include "spectral/big_buffer.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {

std::vector<SurfacePoint> triangulate_view(const Capture& c, const CaptureCamera& cam, std::uint32_t step, const DecodedView& d, double max_gap,
                                           std::uint32_t position) {
  if (!c.projector) throw InputError("triangulation: the capture has no projector");
  const CaptureProjector& pr = *c.projector;
  const Pose& pose = projector_pose(c, position);
  const StepFrame frame = step_frame(c, step);
  const Eigen::Vector3d projector_origin = frame.point(pose.translation);
  // Pixels in parallel into one slot each (huge pages: page faults dominated a vector per row),
  // then compacted in pixel order: the same cloud for any thread count.
  BigBuffer<SurfacePoint> slot(std::size_t(cam.width) * cam.height);
  BigBuffer<std::uint8_t> hit(slot.size(), 0);
  parallel_for(cam.height, [&](std::size_t begin, std::size_t end) {
    for (std::size_t py = begin; py < end; ++py)
      for (std::uint32_t px = 0; px < cam.width; ++px) {
        const std::size_t i = py * cam.width + px;
        if (d.state[i] != kDecoded) continue;
        const PixelRay ray = camera_ray(cam, px + 0.5, static_cast<double>(py) + 0.5, frame);
        const Eigen::Vector3d pd =
            frame.direction(pose.rotation * Eigen::Vector3d((d.column[i] + 0.5 - pr.cx) / pr.focal_px, (d.row[i] + 0.5 - pr.cy) / pr.focal_px, 1.0))
                .normalized();
        // Closest points of o1 + s d1 and o2 + t d2.
        const Eigen::Vector3d w = ray.origin - projector_origin;
        const double b = ray.direction.dot(pd), dd = ray.direction.dot(w), e = pd.dot(w), denom = 1 - b * b;
        if (denom < 1e-8) continue;  // parallel rays
        const double s = (b * e - dd) / denom, t = (e - b * dd) / denom;
        if (s <= 0 || t <= 0) continue;
        const Eigen::Vector3d p1 = ray.origin + s * ray.direction, p2 = projector_origin + t * pd;
        const double gap = (p1 - p2).norm();
        if (gap > max_gap) continue;
        slot[i] = {0.5 * (p1 + p2), static_cast<float>(gap), 0}, hit[i] = 1;
      }
  });
  std::vector<SurfacePoint> out;
  out.reserve(d.decoded);
  for (std::size_t i = 0; i < slot.size(); ++i)
    if (hit[i]) out.push_back(slot[i]);
  return out;
}

namespace {

// A hash grid's cell of `cell` mm a side, and its key (21 bits per axis).
Eigen::Vector3i cell_of(const Eigen::Vector3d& p, double cell) {
  return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell)), static_cast<int>(std::floor(p.y() / cell)), static_cast<int>(std::floor(p.z() / cell)));
}
std::uint64_t key_of_cell(const Eigen::Vector3i& c3) {
  return (static_cast<std::uint64_t>(c3.x() & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(c3.y() & 0x1FFFFF) << 21) | static_cast<std::uint64_t>(c3.z() & 0x1FFFFF);
}

}  // namespace

// Dense clouds (a 1024² camera puts some 500 points in a square millimetre) are searched in m³
// finer cells per cell, ring by ring outward from the point's own, stopping once the k-th nearest
// so far is closer than anything the next ring can hold: the same k distances, sorted and summed
// in the same order, as comparing every pair in the 27 cells, in a fraction of the time.
std::vector<double> neighbour_scores(const std::vector<SurfacePoint>& points, std::size_t k, double cell) {
  auto big_of = [&](const Eigen::Vector3d& p) { return cell_of(p, cell); };
  const auto& key_of = key_of_cell;
  std::unordered_map<std::uint64_t, std::uint32_t> occupied;
  for (const SurfacePoint& p : points) ++occupied[key_of(big_of(p.position))];
  // Fine cells: about 4 points each on a surface (m² of them per occupied cell).
  const double per_cell = static_cast<double>(points.size()) / static_cast<double>(std::max<std::size_t>(occupied.size(), 1));
  const int m = std::clamp(static_cast<int>(std::lround(std::sqrt(per_cell / 4))), 1, 64);
  const double fine = cell / m;
  // A point's fine cell: its cell's, subdivided (from the cell's own corner, so it nests exactly).
  auto fine_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3i b = big_of(p);
    Eigen::Vector3i f;
    for (int a = 0; a < 3; ++a) f[a] = b[a] * m + std::clamp(static_cast<int>(std::floor((p[a] - b[a] * cell) / fine)), 0, m - 1);
    return f;
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i) keyed[i] = {key_of(fine_of(points[i].position)), i};
  std::sort(keyed.begin(), keyed.end());
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> range;  // fine cell → [begin, end) in keyed
  for (std::uint32_t i = 0; i < keyed.size();) {
    std::uint32_t j = i;
    while (j < keyed.size() && keyed[j].first == keyed[i].first) ++j;
    range.emplace(keyed[i].first, std::pair{i, j});
    i = j;
  }
  const double cap = 2 * cell;
  std::vector<double> score(points.size());
  parallel_for(points.size(), [&](std::size_t begin, std::size_t end) {
    std::vector<double> dist, best;
    for (std::size_t i = begin; i < end; ++i) {
      dist.clear();
      const Eigen::Vector3d& p = points[i].position;
      const Eigen::Vector3i f = fine_of(p), lo = (big_of(p).array() - 1) * m, hi = (big_of(p).array() + 2) * m - 1;  // the 27 cells, in fine cells
      for (int ring = 0;; ++ring) {
        for (int z = std::max(f.z() - ring, lo.z()); z <= std::min(f.z() + ring, hi.z()); ++z)
          for (int y = std::max(f.y() - ring, lo.y()); y <= std::min(f.y() + ring, hi.y()); ++y)
            for (int x = std::max(f.x() - ring, lo.x()); x <= std::min(f.x() + ring, hi.x()); ++x) {
              if (std::max({std::abs(x - f.x()), std::abs(y - f.y()), std::abs(z - f.z())}) != ring) continue;  // the ring's shell only
              auto it = range.find(key_of({x, y, z}));
              if (it == range.end()) continue;
              for (std::uint32_t q = it->second.first; q < it->second.second; ++q)
                if (keyed[q].second != i) dist.push_back((points[keyed[q].second].position - p).norm());
            }
        // Points beyond this ring are at least ring · fine away; the whole 27 cells are done past 2m.
        const double beyond = ring * fine;
        if (beyond >= cap || ring > 2 * m) break;
        if (dist.size() >= k) {
          std::nth_element(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(k) - 1, dist.end());
          if (dist[k - 1] <= beyond) break;
        }
      }
      const std::size_t nearest = std::min(k, dist.size());
      std::nth_element(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(nearest) - (nearest > 0), dist.end());
      std::sort(dist.begin(), dist.begin() + static_cast<std::ptrdiff_t>(nearest));
      double sum = 0;
      for (std::size_t n = 0; n < k; ++n) sum += n < dist.size() ? std::min(dist[n], cap) : cap;
      score[i] = sum / static_cast<double>(k);
    }
  });
  return score;
}

namespace {

// Whether each score is within `sigmas` robust σ of their median.
std::vector<char> within_median(const std::vector<double>& score, double sigmas) {
  std::vector<double> sorted = score;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (double& v : sorted) v = std::abs(v - median);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double limit = median + sigmas * 1.4826 * std::max(sorted[sorted.size() / 2], 1e-9);
  std::vector<char> keep(score.size());
  for (std::size_t i = 0; i < score.size(); ++i) keep[i] = score[i] <= limit;
  return keep;
}

}  // namespace

std::vector<SurfacePoint> remove_outliers(const std::vector<SurfacePoint>& points, const OutlierOptions& o) {
  const std::size_t k = o.k;
  if (points.size() <= k + 1) return points;
  // A hash grid of cells about link_mm on a side.
  const double cell = o.link_mm;
  auto key = [&](const Eigen::Vector3d& p) { return key_of_cell(cell_of(p, cell)); };
  std::vector<char> keep;
  if (o.per_view) {
    keep.assign(points.size(), 1);
    std::map<std::uint16_t, std::vector<std::size_t>> views;
    for (std::size_t i = 0; i < points.size(); ++i) views[points[i].view].push_back(i);
    for (const auto& [view, set] : views) {
      if (set.size() <= k + 1) continue;
      std::vector<SurfacePoint> own;
      for (std::size_t i : set) own.push_back(points[i]);
      const std::vector<char> kept = within_median(neighbour_scores(own, k, cell), o.sigmas);
      for (std::size_t j = 0; j < set.size(); ++j) keep[set[j]] = kept[j];
    }
  } else {
    keep = within_median(neighbour_scores(points, k, cell), o.sigmas);
  }

  // Fragments: occupied cells joined to their 26 neighbours (union–find over cells).
  std::unordered_map<std::uint64_t, std::uint32_t> cell_index;
  std::vector<Eigen::Vector3i> cells;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i] && cell_index.emplace(key(points[i].position), static_cast<std::uint32_t>(cells.size())).second) cells.push_back(cell_of(points[i].position, cell));
  std::vector<std::uint32_t> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (std::uint32_t a = 0; a < cells.size(); ++a)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          auto it = cell_index.find(key_of_cell(cells[a] + Eigen::Vector3i(dx, dy, dz)));
          if (it != cell_index.end()) parent[find(a)] = find(it->second);
        }
  std::vector<std::size_t> size(cells.size(), 0);
  const std::size_t agreeing_views = o.agreeing_views;
  std::vector<std::set<std::uint16_t>> views(agreeing_views ? cells.size() : 0);
  for (std::size_t i = 0; i < points.size(); ++i)
    if (keep[i]) {
      const std::uint32_t fragment = find(cell_index.at(key(points[i].position)));
      ++size[fragment];
      if (agreeing_views && views[fragment].size() < agreeing_views) views[fragment].insert(points[i].view);
    }
  std::vector<SurfacePoint> out;
  const double minimum = o.min_fraction * static_cast<double>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!keep[i]) continue;
    const std::uint32_t fragment = find(cell_index.at(key(points[i].position)));
    if (static_cast<double>(size[fragment]) >= minimum || (agreeing_views && views[fragment].size() >= agreeing_views)) out.push_back(points[i]);
  }
  return out;
}

}  // namespace spax
