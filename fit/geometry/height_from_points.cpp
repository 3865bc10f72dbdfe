#include "fit/geometry/height_from_points.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "fit/geometry/delaunay.hpp"
#include "spectral/error.hpp"

namespace spax {

HeightRaster grid_heights(const std::vector<Eigen::Vector3d>& points, double pitch, double extent) {
  if (!(pitch > 0) || !(extent > pitch) || extent / pitch > 16384)
    throw InputError("height raster: pitch " + format_number(pitch) + " mm over " + format_number(extent) + " mm makes no raster (1..16384 cells a side)");
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(points.size());
  for (const auto& p : points) xy.emplace_back(p.x(), p.y());
  const DelaunayTriangulation d(std::move(xy));  // its own copy would be 16 bytes a point more
  auto xy_of = [&](std::uint32_t i) { return Eigen::Vector2d(points[i].x(), points[i].y()); };
  HeightRaster r;
  r.width = r.height = static_cast<std::size_t>(std::floor(extent / pitch));
  r.pitch_mm = pitch;
  r.origin_x_mm = r.origin_y_mm = -0.5 * static_cast<double>(r.width - 1) * pitch;
  r.height_mm.assign(r.width * r.height, 0.0f), r.confidence.assign(r.width * r.height, 0.0f);
  // Point spacing: sqrt(area of the hull / points) from the triangles' total area.
  double area = 0;
  for (const auto& t : d.triangles())
    area += 0.5 * std::abs((xy_of(t[1]) - xy_of(t[0])).x() * (xy_of(t[2]) - xy_of(t[0])).y() - (xy_of(t[1]) - xy_of(t[0])).y() * (xy_of(t[2]) - xy_of(t[0])).x());
  const double spacing = std::sqrt(area / static_cast<double>(points.size()));
  std::vector<char> measured(r.width * r.height, 0);
  long hint = 0;
  for (std::size_t y = 0; y < r.height; ++y)
    for (std::size_t x = 0; x < r.width; ++x) {
      const std::size_t cx = (y % 2 == 0) ? x : r.width - 1 - x;  // boustrophedon keeps the walk short
      const Eigen::Vector2d q(r.origin_x_mm + static_cast<double>(cx) * pitch, r.origin_y_mm + static_cast<double>(y) * pitch);
      const long t = d.locate(q, hint);
      if (t < 0) continue;
      hint = t;
      const auto& v = d.triangles()[static_cast<std::size_t>(t)];
      const Eigen::Vector3d w = d.barycentric(t, q);
      const std::size_t i = y * r.width + cx;
      r.height_mm[i] = static_cast<float>(w[0] * points[v[0]].z() + w[1] * points[v[1]].z() + w[2] * points[v[2]].z());
      const double longest = std::max({(xy_of(v[0]) - xy_of(v[1])).norm(), (xy_of(v[1]) - xy_of(v[2])).norm(), (xy_of(v[2]) - xy_of(v[0])).norm()});
      r.confidence[i] = static_cast<float>(std::min(1.0, 3 * spacing / longest));
      measured[i] = 1;
    }
  // Cells outside the hull: the height of the nearest measured cell (breadth first), confidence 0.
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < measured.size(); ++i)
    if (measured[i]) queue.push_back(i);
  if (queue.empty()) throw InputError("height raster: no point falls inside the raster");
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    const std::size_t x = i % r.width, y = i / r.width;
    const std::size_t next[4] = {x > 0 ? i - 1 : i, x + 1 < r.width ? i + 1 : i, y > 0 ? i - r.width : i, y + 1 < r.height ? i + r.width : i};
    for (std::size_t j : next)
      if (!measured[j]) measured[j] = 1, r.height_mm[j] = r.height_mm[i], queue.push_back(j);
  }
  return r;
}

std::vector<float> raster_normals(const HeightRaster& r, int radius) {
  std::vector<float> out(3 * r.width * r.height);
  const long w = static_cast<long>(r.width), h = static_cast<long>(r.height);
  for (long y = 0; y < h; ++y)
    for (long x = 0; x < w; ++x) {
      // Plane z = a + b dx + c dy over the window: with a symmetric window b = Σ dx z / Σ dx².
      double sxz = 0, syz = 0, sxx = 0, syy = 0, sx = 0, sy = 0, sz = 0, n = 0;
      for (long j = std::max(0L, y - radius); j <= std::min(h - 1, y + radius); ++j)
        for (long i = std::max(0L, x - radius); i <= std::min(w - 1, x + radius); ++i) {
          const double dx = static_cast<double>(i - x) * r.pitch_mm, dy = static_cast<double>(j - y) * r.pitch_mm, z = r.height_mm[static_cast<std::size_t>(j * w + i)];
          sxz += dx * z, syz += dy * z, sxx += dx * dx, syy += dy * dy, sx += dx, sy += dy, sz += z, n += 1;
        }
      // Centre the sums (the window is cut at the border, so it may not be symmetric).
      const double cxx = sxx - sx * sx / n, cyy = syy - sy * sy / n, cxz = sxz - sx * sz / n, cyz = syz - sy * sz / n;
      const double b = cxx > 0 ? cxz / cxx : 0, c = cyy > 0 ? cyz / cyy : 0;
      const Eigen::Vector3d normal = Eigen::Vector3d(-b, -c, 1).normalized();
      for (int k = 0; k < 3; ++k) out[3 * static_cast<std::size_t>(y * w + x) + static_cast<std::size_t>(k)] = static_cast<float>(normal[k]);
    }
  return out;
}

}  // namespace spax
