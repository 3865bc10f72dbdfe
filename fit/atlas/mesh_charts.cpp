#include "fit/atlas/mesh_charts.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include <Eigen/Geometry>

namespace spax {
namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

struct Faces {
  std::vector<Vec3> normal, centre;
  std::vector<double> area;
};

Faces face_geometry(const TriangleMesh& mesh) {
  Faces f;
  for (const auto& t : mesh.faces) {
    const Vec3 a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(), c = mesh.positions[t[2]].cast<double>();
    Vec3 n = (b - a).cross(c - a);
    f.area.push_back(n.norm() / 2);
    // The mesh's smooth normals where it has them: a reconstructed mesh's faces carry the
    // points' noise, which would cut charts along no feature.
    if (!mesh.normals.empty()) n = (mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]]).cast<double>();
    f.normal.push_back(n.squaredNorm() > 0 ? Vec3(n.normalized()) : Vec3(Vec3::UnitZ()));
    f.centre.push_back((a + b + c) / 3);
  }
  return f;
}

struct Entry {
  double distance;
  std::uint32_t face, chart;
  bool operator>(const Entry& o) const { return distance > o.distance; }
};
using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

struct Growth {
  const TriangleMesh& mesh;
  const Faces& faces;
  const std::vector<std::array<std::uint32_t, 3>>& neighbours;
  double min_cos;
  std::vector<std::uint32_t> chart;  // per face

  void push_neighbours(Queue& queue, const Entry& e) const {
    for (std::uint32_t g : neighbours[e.face])
      if (g != kNone && chart[g] == kNone) queue.push({e.distance + (faces.centre[g] - faces.centre[e.face]).norm(), g, e.chart});
  }
  // Several charts at once, each within the cone of its fixed normal, nearest seed first.
  void grow_from(const std::vector<std::uint32_t>& seeds, const std::vector<Vec3>& normals) {
    Queue queue;
    for (std::uint32_t c = 0; c < seeds.size(); ++c) queue.push({0, seeds[c], c});
    while (!queue.empty()) {
      const Entry e = queue.top();
      queue.pop();
      if (chart[e.face] != kNone || faces.normal[e.face].dot(normals[e.chart]) < min_cos) continue;
      chart[e.face] = e.chart;
      push_neighbours(queue, e);
    }
  }
  // Faces no chart took: each connected patch of them under `small` faces joins the neighbouring
  // chart whose normal is nearest (a little past its cone: a chart of a few faces is worse); the
  // rest seed new charts whose cones follow their growing mean normals.
  void adopt_leftovers(std::size_t small, const std::vector<Vec3>& normals) {
    std::vector<char> seen(chart.size(), 0);
    for (std::uint32_t seed = 0; seed < chart.size(); ++seed) {
      if (chart[seed] != kNone || seen[seed]) continue;
      std::vector<std::uint32_t> patch{seed};
      seen[seed] = 1;
      for (std::size_t k = 0; k < patch.size() && patch.size() < small; ++k)
        for (std::uint32_t g : neighbours[patch[k]])
          if (g != kNone && chart[g] == kNone && !seen[g]) seen[g] = 1, patch.push_back(g);
      if (patch.size() >= small) {
        for (std::uint32_t f : patch) seen[f] = 0;  // left to greedy()
        continue;
      }
      Vec3 mean = Vec3::Zero();
      for (std::uint32_t f : patch) mean += faces.area[f] * faces.normal[f];
      std::uint32_t best = kNone;
      double agreement = -2;
      for (std::uint32_t f : patch)
        for (std::uint32_t g : neighbours[f])
          if (g != kNone && chart[g] != kNone && normals[chart[g]].dot(mean.normalized()) > agreement) agreement = normals[chart[g]].dot(mean.normalized()), best = chart[g];
      if (best != kNone)
        for (std::uint32_t f : patch) chart[f] = best;
    }
  }
  void greedy(std::uint32_t& count) {
    for (std::uint32_t seed = 0; seed < chart.size(); ++seed) {
      if (chart[seed] != kNone) continue;
      const std::uint32_t c = count++;
      Vec3 sum = Vec3::Zero();
      Queue queue;
      queue.push({0, seed, c});
      while (!queue.empty()) {
        const Entry e = queue.top();
        queue.pop();
        if (chart[e.face] != kNone) continue;
        const Vec3 next = sum + faces.area[e.face] * faces.normal[e.face];
        if (e.face != seed && faces.normal[e.face].dot(next.normalized()) < min_cos) continue;
        chart[e.face] = c, sum = next;
        push_neighbours(queue, e);
      }
    }
  }
};

}  // namespace

std::vector<std::array<std::uint32_t, 3>> face_neighbours(const TriangleMesh& mesh) {
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> edges;  // (a, b) sorted → faces·3 + k
  edges.reserve(mesh.faces.size() * 2);
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint64_t a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
      edges[std::min(a, b) << 32 | std::max(a, b)].push_back(3 * f + k);
    }
  std::vector<std::array<std::uint32_t, 3>> out(mesh.faces.size(), {kNone, kNone, kNone});
  for (const auto& [edge, sides] : edges)
    if (sides.size() == 2) {
      out[sides[0] / 3][sides[0] % 3] = sides[1] / 3;
      out[sides[1] / 3][sides[1] % 3] = sides[0] / 3;
    }
  return out;
}

std::vector<std::uint32_t> segment_charts(const TriangleMesh& mesh, const ChartOptions& o, std::uint32_t& count) {
  const Faces faces = face_geometry(mesh);
  const auto neighbours = face_neighbours(mesh);
  Growth growth{mesh, faces, neighbours, std::cos(o.max_angle_deg * M_PI / 180), std::vector<std::uint32_t>(mesh.faces.size(), kNone)};
  count = 0;
  growth.greedy(count);
  auto mean_normals = [&] {
    std::vector<Vec3> sum(count, Vec3::Zero());
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) sum[growth.chart[f]] += faces.area[f] * faces.normal[f];
    for (Vec3& n : sum) n = n.squaredNorm() > 0 ? Vec3(n.normalized()) : Vec3(Vec3::UnitZ());
    return sum;
  };
  for (int iteration = 0; iteration < o.lloyd_iterations; ++iteration) {
    // Each chart's new seed: of its faces well inside its cone, the one nearest its centroid.
    const std::vector<Vec3> normals = mean_normals();
    std::vector<Vec3> centroid(count, Vec3::Zero());
    std::vector<double> area(count, 0);
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) centroid[growth.chart[f]] += faces.area[f] * faces.centre[f], area[growth.chart[f]] += faces.area[f];
    std::vector<std::uint32_t> seed(count, kNone);
    std::vector<double> best(count, INFINITY);
    const double inner_cos = std::cos(o.max_angle_deg * M_PI / 360);
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) {
      const std::uint32_t c = growth.chart[f];
      const double d = (faces.centre[f] - centroid[c] / std::max(area[c], 1e-300)).squaredNorm() + (faces.normal[f].dot(normals[c]) < inner_cos ? 1e12 : 0);
      if (d < best[c]) best[c] = d, seed[c] = f;
    }
    std::fill(growth.chart.begin(), growth.chart.end(), kNone);
    growth.grow_from(seed, normals);
    growth.adopt_leftovers(o.min_faces, normals);
    growth.greedy(count);
    // Charts that lost every face to their neighbours are renumbered away.
    std::vector<std::uint32_t> index(count, kNone);
    std::uint32_t next = 0;
    for (std::uint32_t& c : growth.chart) {
      if (index[c] == kNone) index[c] = next++;
      c = index[c];
    }
    count = next;
  }
  // Small charts (in faces or area) join the neighbouring chart whose mean normal is nearest
  // theirs, a larger one where there is one; repeated while merging still helps.
  for (int pass = 0; pass < 8; ++pass) {
    const std::vector<Vec3> normals = mean_normals();
    std::vector<std::size_t> size(count, 0);
    std::vector<double> area(count, 0);
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) ++size[growth.chart[f]], area[growth.chart[f]] += faces.area[f];
    auto small = [&](std::uint32_t c) { return size[c] < o.min_faces || area[c] < o.min_area_mm2; };
    std::vector<std::uint32_t> into(count);
    for (std::uint32_t c = 0; c < count; ++c) into[c] = c;
    std::vector<double> best(count, -3);
    for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) {
      const std::uint32_t c = growth.chart[f];
      if (!small(c)) continue;
      for (std::uint32_t g : neighbours[f]) {
        if (g == kNone || growth.chart[g] == c) continue;
        const std::uint32_t d = growth.chart[g];
        const double score = normals[d].dot(normals[c]) + (small(d) ? -2 : 0);  // a large neighbour first
        if (score > best[c] && !(small(d) && into[d] == c)) best[c] = score, into[c] = d;
      }
    }
    // Follow chains (a small chart into a small one that itself moves) to their end.
    for (std::uint32_t c = 0; c < count; ++c)
      for (int hops = 0; hops < 8 && into[into[c]] != into[c]; ++hops) into[c] = into[into[c]];
    std::vector<std::uint32_t> index(count, kNone);
    std::uint32_t next = 0;
    for (std::uint32_t& c : growth.chart) {
      c = into[c];
      if (index[c] == kNone) index[c] = next++;
      c = index[c];
    }
    const bool changed = next < count;
    count = next;
    if (!changed) break;
  }
  return growth.chart;
}

}  // namespace spax
