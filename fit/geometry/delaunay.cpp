#include "fit/geometry/delaunay.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "spectral/error.hpp"

namespace spax {
namespace {

double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// > 0 when d lies inside the circumcircle of the counter-clockwise triangle abc.
double in_circle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double adx = a.x() - d.x(), ady = a.y() - d.y(), bdx = b.x() - d.x(), bdy = b.y() - d.y(), cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double ad = adx * adx + ady * ady, bd = bdx * bdx + bdy * bdy, cd = cdx * cdx + cdy * cdy;
  return adx * (bdy * cd - bd * cdy) - ady * (bdx * cd - bd * cdx) + ad * (bdx * cdy - bdy * cdx);
}

// Interleaved bits of two 16-bit cell indices: nearby points get nearby codes.
std::uint32_t morton(std::uint32_t x, std::uint32_t y) {
  auto spread = [](std::uint32_t v) {
    v &= 0xFFFF;
    v = (v | (v << 8)) & 0x00FF00FF;
    v = (v | (v << 4)) & 0x0F0F0F0F;
    v = (v | (v << 2)) & 0x33333333;
    return (v | (v << 1)) & 0x55555555;
  };
  return spread(x) | (spread(y) << 1);
}

// A slot of the triangulation under construction. Slots of triangles a cavity removed are
// reused (else Bowyer–Watson leaves about three dead triangles per point: 2.5 GB of them for the
// 8 M points of a 1024² capture); `serial` keeps the order they were made in, which is the
// order the result lists them.
struct Triangle {
  std::array<std::uint32_t, 3> v;
  std::array<std::int32_t, 3> n;  // neighbour across the edge opposite v[k], −1 none
  std::uint32_t serial = 0;
  bool alive = true;
};

}  // namespace

DelaunayTriangulation::DelaunayTriangulation(std::vector<Eigen::Vector2d> input) {
  if (input.size() < 3) throw InputError("Delaunay triangulation: " + std::to_string(input.size()) + " points; at least 3 are needed");
  // Triangles made in all stay below 8 per point (serials and slots are 32-bit).
  if (input.size() >= (std::size_t(1) << 28)) throw InputError("Delaunay triangulation: " + std::to_string(input.size()) + " points; at most 2^28 are supported");
  Eigen::Vector2d lo = input[0], hi = input[0];
  for (const auto& p : input) {
    if (!p.allFinite()) throw InputError("Delaunay triangulation: a point is not finite");
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const double extent = std::max((hi - lo).maxCoeff(), 1e-12), eps = 1e-9 * extent;
  // Insertion order along a Morton curve.
  std::vector<std::uint32_t> order(input.size());
  std::iota(order.begin(), order.end(), 0u);
  std::vector<std::uint32_t> code(input.size());
  for (std::size_t i = 0; i < input.size(); ++i) {
    const Eigen::Vector2d q = (input[i] - lo) / extent * 65535.0;
    code[i] = morton(static_cast<std::uint32_t>(q.x()), static_cast<std::uint32_t>(q.y()));
  }
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });

  // Vertices: the input points, then a super-triangle far outside them.
  points_ = std::move(input);
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const double big = 50 * extent;
  const std::uint32_t s0 = static_cast<std::uint32_t>(points_.size());
  points_.push_back(centre + Eigen::Vector2d(-big, -big));
  points_.push_back(centre + Eigen::Vector2d(big, -big));
  points_.push_back(centre + Eigen::Vector2d(0, big));
  std::vector<Triangle> tris{{{s0, s0 + 1, s0 + 2}, {-1, -1, -1}, 0, true}};
  tris.reserve(2 * s0 + 16);  // alive: about 2 per point
  std::vector<std::int32_t> free_slots;
  std::uint32_t made = 1;
  auto make = [&](const Triangle& t) {
    std::int32_t id;
    if (free_slots.empty()) id = static_cast<std::int32_t>(tris.size()), tris.push_back(t);
    else id = free_slots.back(), free_slots.pop_back(), tris[static_cast<std::size_t>(id)] = t;
    tris[static_cast<std::size_t>(id)].serial = made++;
    return id;
  };

  // A triangle with one super vertex stands for one with a vertex at infinity: its circumcircle
  // is the open half-plane beyond its finite edge. Treating it so (rather than by the super
  // vertex's finite coordinates) makes the result the Delaunay triangulation of the convex hull.
  auto in_cavity = [&](const Triangle& q, const Eigen::Vector2d& d) {
    int supers = 0, at = 0;
    for (int k = 0; k < 3; ++k)
      if (q.v[k] >= s0) ++supers, at = k;
    if (supers != 1) return in_circle(points_[q.v[0]], points_[q.v[1]], points_[q.v[2]], d) > 0;
    const Eigen::Vector2d &a = points_[q.v[(at + 1) % 3]], &b = points_[q.v[(at + 2) % 3]];
    const double side = orient(a, b, d);
    if (side != 0) return side > 0;
    return (d - a).dot(d - b) < 0;  // on the edge's line: inside only between a and b
  };
  std::vector<std::int32_t> bad, stack, fresh;
  std::vector<char> is_bad;
  struct Edge {
    std::uint32_t a, b;
    std::int32_t outside;
  };
  std::vector<Edge> boundary;
  std::int32_t last = 0;
  for (std::uint32_t index : order) {
    const Eigen::Vector2d& p = points_[index];
    // Walk to the triangle containing p.
    std::int32_t t = last;
    for (std::size_t steps = 0; steps < tris.size() + 3; ++steps) {
      const Triangle& tr = tris[static_cast<std::size_t>(t)];
      std::int32_t next = -1;
      for (int k = 0; k < 3 && next < 0; ++k)
        if (orient(points_[tr.v[(k + 1) % 3]], points_[tr.v[(k + 2) % 3]], p) < 0) next = tr.n[k];
      if (next < 0) break;
      t = next;
    }
    const Triangle& home = tris[static_cast<std::size_t>(t)];
    bool duplicate = false;
    for (int k = 0; k < 3; ++k) duplicate = duplicate || (points_[home.v[k]] - p).norm() <= eps;
    if (duplicate) continue;
    // The cavity: triangles whose circumcircle holds p, connected to the one containing it.
    bad.clear(), stack.assign(1, t);
    is_bad.resize(tris.size(), 0);
    is_bad[static_cast<std::size_t>(t)] = 1;
    while (!stack.empty()) {
      const std::int32_t c = stack.back();
      stack.pop_back();
      bad.push_back(c);
      for (std::int32_t nb : tris[static_cast<std::size_t>(c)].n) {
        if (nb < 0 || is_bad[static_cast<std::size_t>(nb)]) continue;
        if (in_cavity(tris[static_cast<std::size_t>(nb)], p)) {
          is_bad[static_cast<std::size_t>(nb)] = 1;
          stack.push_back(nb);
        }
      }
    }
    boundary.clear();
    for (std::int32_t c : bad) {
      const Triangle& tr = tris[static_cast<std::size_t>(c)];
      for (int k = 0; k < 3; ++k)
        if (tr.n[k] < 0 || !is_bad[static_cast<std::size_t>(tr.n[k])]) boundary.push_back({tr.v[(k + 1) % 3], tr.v[(k + 2) % 3], tr.n[k]});
    }
    // Their slots take the new triangles (made in the same order, so the same triangulation).
    for (auto it = bad.rbegin(); it != bad.rend(); ++it) tris[static_cast<std::size_t>(*it)].alive = false, is_bad[static_cast<std::size_t>(*it)] = 0, free_slots.push_back(*it);
    // Fan the cavity's boundary to p: (a, b, p) for each boundary edge a → b.
    fresh.clear();
    for (const Edge& e : boundary) {
      const std::int32_t id = make({{e.a, e.b, index}, {-1, -1, e.outside}, 0, true});
      fresh.push_back(id);
      if (e.outside >= 0) {
        Triangle& o = tris[static_cast<std::size_t>(e.outside)];
        for (int k = 0; k < 3; ++k)
          if (o.v[(k + 1) % 3] == e.b && o.v[(k + 2) % 3] == e.a) o.n[k] = id;
      }
    }
    // New triangles meet along edges through p: (a, b, p) and (b, c, p) share b–p.
    for (std::int32_t i : fresh)
      for (std::int32_t j : fresh) {
        if (i == j) continue;
        if (tris[static_cast<std::size_t>(i)].v[1] == tris[static_cast<std::size_t>(j)].v[0]) tris[static_cast<std::size_t>(i)].n[0] = j, tris[static_cast<std::size_t>(j)].n[1] = i;
      }
    last = fresh.back();
    is_bad.resize(tris.size(), 0);
  }

  // Keep the triangles of the input points only, in the order they were made, renumbered, with
  // their adjacency.
  std::vector<std::int32_t> kept;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const Triangle& tr = tris[i];
    if (tr.alive && tr.v[0] < s0 && tr.v[1] < s0 && tr.v[2] < s0) kept.push_back(static_cast<std::int32_t>(i));
  }
  std::sort(kept.begin(), kept.end(), [&](std::int32_t a, std::int32_t b) { return tris[static_cast<std::size_t>(a)].serial < tris[static_cast<std::size_t>(b)].serial; });
  std::vector<std::int32_t> renumber(tris.size(), -1);
  for (std::size_t i = 0; i < kept.size(); ++i) renumber[static_cast<std::size_t>(kept[i])] = static_cast<std::int32_t>(i);
  triangles_.resize(kept.size()), neighbours_.resize(kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const Triangle& tr = tris[static_cast<std::size_t>(kept[i])];
    triangles_[i] = tr.v;
    for (int k = 0; k < 3; ++k) neighbours_[i][k] = tr.n[k] >= 0 ? renumber[static_cast<std::size_t>(tr.n[k])] : -1;
  }
  points_.resize(s0);
  if (triangles_.empty()) throw InputError("Delaunay triangulation: the points lie on one line");
}

long DelaunayTriangulation::locate(const Eigen::Vector2d& p, long hint) const {
  long t = (hint >= 0 && static_cast<std::size_t>(hint) < triangles_.size()) ? hint : 0;
  for (std::size_t steps = 0; steps < triangles_.size() + 3; ++steps) {
    const auto& v = triangles_[static_cast<std::size_t>(t)];
    long next = -2;
    for (int k = 0; k < 3 && next == -2; ++k)
      if (orient(points_[v[(k + 1) % 3]], points_[v[(k + 2) % 3]], p) < -1e-12) next = neighbours_[static_cast<std::size_t>(t)][k];
    if (next == -2) return t;
    if (next < 0) return -1;  // across a hull edge: outside
    t = next;
  }
  return -1;
}

Eigen::Vector3d DelaunayTriangulation::barycentric(long t, const Eigen::Vector2d& p) const {
  const auto& v = triangles_[static_cast<std::size_t>(t)];
  const Eigen::Vector2d &a = points_[v[0]], &b = points_[v[1]], &c = points_[v[2]];
  const double area = orient(a, b, c);
  return {orient(b, c, p) / area, orient(c, a, p) / area, orient(a, b, p) / area};
}

}  // namespace spax
