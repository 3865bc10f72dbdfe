#include "fit/atlas/texture_atlas.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "fit/atlas/chart_flattening.hpp"
#include "fit/atlas/chart_packing.hpp"
#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

using Point2 = Eigen::Vector2d;

// The y range of triangle abc within the slab x0 ≤ x ≤ x1 (unchanged when they do not meet).
void slab_range(const Point2& a, const Point2& b, const Point2& c, double x0, double x1, double& low, double& high) {
  const Point2* corner[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Point2& p = *corner[k];
    const Point2& q = *corner[(k + 1) % 3];
    if (p.x() >= x0 && p.x() <= x1) low = std::min(low, p.y()), high = std::max(high, p.y());
    for (double x : {x0, x1})
      if ((p.x() - x) * (q.x() - x) < 0) {
        const double y = p.y() + (q.y() - p.y()) * (x - p.x()) / (q.x() - p.x());
        low = std::min(low, y), high = std::max(high, y);
      }
  }
}

// A chart's footprint at texel coordinates `q` (its geometry from `reach` + 1 up): every texel
// whose centre lies within `reach` (per axis) of a face. A reach of 1 is what bilinear filtering
// reads around a point of the chart, and no two charts' footprints may share a texel.
ChartFootprint footprint(const std::vector<Point2>& q, const std::vector<std::array<std::uint32_t, 3>>& faces, double reach) {
  double right = 0, top = 0;
  for (const Point2& p : q) right = std::max(right, p.x()), top = std::max(top, p.y());
  ChartFootprint f;
  f.width = static_cast<std::uint32_t>(std::ceil(right + reach)) + 1;
  f.height = static_cast<std::uint32_t>(std::ceil(top + reach)) + 1;
  std::vector<double> low(f.width, INFINITY), high(f.width, -INFINITY);
  for (const auto& t : faces) {
    const Point2 &a = q[t[0]], &b = q[t[1]], &c = q[t[2]];
    const double x_min = std::min({a.x(), b.x(), c.x()}), x_max = std::max({a.x(), b.x(), c.x()});
    for (auto i = static_cast<std::int64_t>(std::ceil(x_min - reach)); i <= static_cast<std::int64_t>(std::floor(x_max + reach)) && i < f.width; ++i)
      if (i >= 0) slab_range(a, b, c, static_cast<double>(i) - reach, static_cast<double>(i) + reach, low[static_cast<std::size_t>(i)], high[static_cast<std::size_t>(i)]);
  }
  f.bottom.assign(f.width, 0), f.top.assign(f.width, 0);
  for (std::uint32_t i = 0; i < f.width; ++i)
    if (low[i] <= high[i]) {
      f.bottom[i] = std::max(0, static_cast<std::int32_t>(std::ceil(low[i] - reach)));
      f.top[i] = static_cast<std::int32_t>(std::floor(high[i] + reach)) + 1;
      f.height = std::max<std::uint32_t>(f.height, static_cast<std::uint32_t>(f.top[i]));
    }
  return f;
}

// Splits a chart's faces by the plane through their centre across their longest extent, into
// the connected pieces on either side.
std::vector<std::vector<std::uint32_t>> split_chart(const TriangleMesh& mesh, const std::vector<std::uint32_t>& faces,
                                                    const std::vector<std::array<std::uint32_t, 3>>& neighbours) {
  std::vector<Vec3> centre;
  Vec3 mean = Vec3::Zero();
  for (std::uint32_t f : faces) {
    const auto& t = mesh.faces[f];
    centre.push_back((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]).cast<double>() / 3);
    mean += centre.back();
  }
  mean /= static_cast<double>(faces.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& c : centre) scatter += (c - mean) * (c - mean).transpose();
  const Vec3 axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  std::unordered_map<std::uint32_t, int> side;  // face → 0 or 1
  for (std::size_t i = 0; i < faces.size(); ++i) side[faces[i]] = (centre[i] - mean).dot(axis) > 0;
  std::vector<std::vector<std::uint32_t>> pieces;
  std::unordered_map<std::uint32_t, char> done;
  for (std::uint32_t seed : faces) {
    if (done[seed]) continue;
    std::vector<std::uint32_t> piece{seed};
    done[seed] = 1;
    for (std::size_t k = 0; k < piece.size(); ++k)
      for (std::uint32_t g : neighbours[piece[k]]) {
        auto it = side.find(g);
        if (it != side.end() && it->second == side[seed] && !done[g]) done[g] = 1, piece.push_back(g);
      }
    pieces.push_back(std::move(piece));
  }
  // Crumbs (a few faces cut off along the plane) join the piece they border.
  const std::size_t crumb = std::max<std::size_t>(2, faces.size() / 20);
  std::unordered_map<std::uint32_t, std::size_t> piece_of;
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (std::uint32_t f : pieces[p]) piece_of[f] = p;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (pieces[p].size() >= crumb || pieces[p].empty()) continue;
    std::size_t into = p;
    for (std::uint32_t f : pieces[p])
      for (std::uint32_t g : neighbours[f]) {
        auto it = piece_of.find(g);
        if (it != piece_of.end() && it->second != p && pieces[it->second].size() >= crumb) into = it->second;
      }
    if (into == p) continue;
    for (std::uint32_t f : pieces[p]) piece_of[f] = into, pieces[into].push_back(f);
    pieces[p].clear();
  }
  std::erase_if(pieces, [](const auto& piece) { return piece.empty(); });
  return pieces;
}

// A chart's own L2 stretch (Sander et al.: area-weighted over its faces).
double chart_stretch(const TriangleMesh& mesh, const FlatChart& chart) {
  double weighted = 0, weight = 0;
  for (const auto& t : chart.faces) {
    const Vec3 p0 = mesh.positions[chart.vertices[t[0]]].cast<double>(), p1 = mesh.positions[chart.vertices[t[1]]].cast<double>(),
               p2 = mesh.positions[chart.vertices[t[2]]].cast<double>();
    const double a = (p1 - p0).cross(p2 - p0).norm() / 2;
    const FaceStretch s = face_stretch(p0, p1, p2, chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]);
    if (!std::isfinite(s.l2)) return INFINITY;
    weighted += s.l2 * s.l2 * a, weight += a;
  }
  return weight > 0 ? std::sqrt(weighted / weight) : 1;
}

}  // namespace

TextureAtlas build_atlas(const TriangleMesh& mesh, const AtlasOptions& o) {
  if (mesh.faces.empty()) throw InputError("atlas: the mesh has no faces");
  if (!(o.pitch_mm > 0)) throw InputError("atlas: a texel pitch of " + std::to_string(o.pitch_mm) + " mm");
  const double area = mesh.surface_area();
  if (area / (o.pitch_mm * o.pitch_mm) > static_cast<double>(o.max_texels))
    throw InputError("atlas: at a pitch of " + std::to_string(o.pitch_mm) + " mm the surface's " + std::to_string(static_cast<long long>(area)) +
                     " mm² need " + std::to_string(static_cast<long long>(area / (o.pitch_mm * o.pitch_mm))) + " texels, more than " +
                     std::to_string(o.max_texels) + ": give a larger pitch");
  std::uint32_t count = 0;
  // A chart a few texels across is mostly gutter: charts under (4 texels)² join a neighbour (one
  // stretched too far by it is split again below).
  ChartOptions charts = o.charts;
  charts.min_area_mm2 = std::max(charts.min_area_mm2, 16 * o.pitch_mm * o.pitch_mm);
  const std::vector<std::uint32_t> segment = segment_charts(mesh, charts, count);
  const auto neighbours = face_neighbours(mesh);
  std::deque<std::vector<std::uint32_t>> pending(count);
  for (std::uint32_t f = 0; f < mesh.faces.size(); ++f) pending[segment[f]].push_back(f);
  // Flattened charts; one the map folds or stretches too far is split and its pieces flattened in turn.
  std::vector<std::vector<std::uint32_t>> chart_faces;
  std::vector<FlatChart> flat;
  while (!pending.empty()) {
    std::vector<std::uint32_t> faces = std::move(pending.front());
    pending.pop_front();
    if (faces.empty()) continue;
    FlatChart chart = flatten_chart(mesh, faces);
    // A fold of slivers (Poisson's marching cubes leaves faces of almost no area) smaller than a
    // hundredth of a texel holds no texel centre; a larger one, or too much stretch, splits it.
    const bool folded = chart.flipped_area > 0.01 * o.pitch_mm * o.pitch_mm;
    // Charts under twice the smallest a segmentation keeps are not split (their crumbs would be
    // mostly gutter); what they fold or stretch stays, measured in the atlas's numbers.
    const double stretch = chart_stretch(mesh, chart);
    if ((folded || stretch > o.max_chart_stretch) && faces.size() >= 2 * charts.min_faces) {
      auto pieces = split_chart(mesh, faces, neighbours);
      if (pieces.size() > 1) {  // one piece: the plane cuts nothing off
        for (auto& piece : pieces) pending.push_back(std::move(piece));
        continue;
      }
    }
    // A chart left folded or stretched takes the projection onto its plane where that is better.
    if (folded || stretch > o.max_chart_stretch) {
      FlatChart projected = project_chart(mesh, faces);
      const bool projected_folded = projected.flipped_area > 0.01 * o.pitch_mm * o.pitch_mm;
      if ((!projected_folded && folded) || (projected_folded == folded && chart_stretch(mesh, projected) < stretch)) chart = std::move(projected);
    }
    chart_faces.push_back(std::move(faces));
    flat.push_back(std::move(chart));
  }
  // Footprints at the pitch, in the four orientations the packing tries.
  const double reach = 0.5 + o.gutter_texels, g = reach + 1;
  auto texel_coordinates = [&](const FlatChart& c, int quarters) {
    const double w = c.size.x(), h = c.size.y();
    std::vector<Point2> q;
    for (const Point2& p : c.uv) {
      const Point2 turned = quarters == 0 ? p : quarters == 1 ? Point2(h - p.y(), p.x()) : quarters == 2 ? Point2(w - p.x(), h - p.y()) : Point2(p.y(), w - p.x());
      q.push_back(turned / o.pitch_mm + Point2(g, g));
    }
    return q;
  };
  std::vector<std::array<ChartFootprint, 4>> footprints(flat.size());
  parallel_for(flat.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
      for (int k = 0; k < 4; ++k) footprints[c][static_cast<std::size_t>(k)] = footprint(texel_coordinates(flat[c], k), flat[c].faces, reach);
  });
  // The width: a few around the square of the footprints' area; the packing with the least area.
  double total = 0;
  std::uint32_t narrowest = 1;
  for (const auto& f : footprints) {
    total += static_cast<double>(std::min(f[0].width * f[0].height, f[1].width * f[1].height));
    narrowest = std::max(narrowest, std::min(f[0].width, f[1].width));
  }
  AtlasPacking packing;
  for (double k : {0.85, 0.95, 1.05, 1.15, 1.3}) {
    const auto width = std::max(narrowest, static_cast<std::uint32_t>(std::ceil(k * std::sqrt(total))));
    AtlasPacking p = pack_charts(footprints, width);
    if (packing.placements.empty() || std::uint64_t{p.width} * p.height < std::uint64_t{packing.width} * packing.height) packing = std::move(p);
  }
  packing.width = std::max<std::uint32_t>(packing.width, 2), packing.height = std::max<std::uint32_t>(packing.height, 2);
  if (std::uint64_t{packing.width} * packing.height > o.max_texels)
    throw InputError("atlas: " + std::to_string(packing.width) + " × " + std::to_string(packing.height) + " texels, more than " + std::to_string(o.max_texels) + ": give a larger pitch");

  TextureAtlas out;
  out.width = packing.width, out.height = packing.height, out.charts = static_cast<std::uint32_t>(flat.size()), out.pitch_mm = o.pitch_mm;
  out.mesh.faces.resize(mesh.faces.size());
  out.mesh.face_region = mesh.face_region;
  out.face_chart.resize(mesh.faces.size());
  double weighted = 0, weight = 0;
  for (std::size_t c = 0; c < flat.size(); ++c) {
    const FlatChart& chart = flat[c];
    const ChartPlacement& place = packing.placements[c];
    const std::vector<Point2> q = texel_coordinates(chart, place.quarters);
    const auto first = static_cast<std::uint32_t>(out.mesh.positions.size());
    for (std::size_t v = 0; v < chart.vertices.size(); ++v) {
      const std::uint32_t s = chart.vertices[v];
      out.source_vertex.push_back(s);
      out.mesh.positions.push_back(mesh.positions[s]);
      if (!mesh.normals.empty()) out.mesh.normals.push_back(mesh.normals[s]);
      if (!mesh.tangents.empty()) out.mesh.tangents.push_back(mesh.tangents[s]);
      out.mesh.uvs.emplace_back(static_cast<float>((place.x + q[v].x()) / (out.width - 1)), static_cast<float>((place.y + q[v].y()) / (out.height - 1)));
    }
    for (std::size_t k = 0; k < chart_faces[c].size(); ++k) {
      const std::uint32_t f = chart_faces[c][k];
      const auto& t = chart.faces[k];
      out.mesh.faces[f] = {first + t[0], first + t[1], first + t[2]};
      out.face_chart[f] = static_cast<std::uint32_t>(c);
      const Vec3 p0 = mesh.positions[chart.vertices[t[0]]].cast<double>(), p1 = mesh.positions[chart.vertices[t[1]]].cast<double>(),
                 p2 = mesh.positions[chart.vertices[t[2]]].cast<double>();
      const double a = (p1 - p0).cross(p2 - p0).norm() / 2;
      const FaceStretch s = face_stretch(p0, p1, p2, chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]);
      if (std::isfinite(s.l2)) weighted += s.l2 * s.l2 * a, weight += a;
      if (std::isfinite(s.linf)) out.max_stretch = std::max(out.max_stretch, s.linf);
    }
  }
  out.l2_stretch = weight > 0 ? std::sqrt(weighted / weight) : 1;
  for (const AtlasTexel& t : atlas_texels(out, &out.overlapping_texels)) out.texels += t.face != UINT32_MAX;
  out.utilisation = static_cast<double>(out.texels) / (static_cast<double>(out.width) * out.height);
  return out;
}

std::vector<AtlasTexel> atlas_texels(const TextureAtlas& atlas, std::size_t* overlaps) {
  const std::size_t w = atlas.width, h = atlas.height;
  std::vector<AtlasTexel> texels(w * h);
  std::size_t clashes = 0;
  const TriangleMesh& m = atlas.mesh;
  for (std::uint32_t f = 0; f < m.faces.size(); ++f) {
    Point2 q[3];
    for (int k = 0; k < 3; ++k) q[k] = Point2(m.uvs[m.faces[f][k]].x() * static_cast<double>(w - 1), m.uvs[m.faces[f][k]].y() * static_cast<double>(h - 1));
    const double det = (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[2] - q[0]).x() * (q[1] - q[0]).y();
    if (!(std::abs(det) > 0)) continue;
    const auto x0 = static_cast<std::int64_t>(std::ceil(std::min({q[0].x(), q[1].x(), q[2].x()}) - 1e-9));
    const auto x1 = static_cast<std::int64_t>(std::floor(std::max({q[0].x(), q[1].x(), q[2].x()}) + 1e-9));
    const auto y0 = static_cast<std::int64_t>(std::ceil(std::min({q[0].y(), q[1].y(), q[2].y()}) - 1e-9));
    const auto y1 = static_cast<std::int64_t>(std::floor(std::max({q[0].y(), q[1].y(), q[2].y()}) + 1e-9));
    for (std::int64_t y = std::max<std::int64_t>(y0, 0); y <= std::min<std::int64_t>(y1, static_cast<std::int64_t>(h) - 1); ++y)
      for (std::int64_t x = std::max<std::int64_t>(x0, 0); x <= std::min<std::int64_t>(x1, static_cast<std::int64_t>(w) - 1); ++x) {
        const Point2 d = Point2(static_cast<double>(x), static_cast<double>(y)) - q[0];
        const double b1 = (d.x() * (q[2] - q[0]).y() - (q[2] - q[0]).x() * d.y()) / det;
        const double b2 = ((q[1] - q[0]).x() * d.y() - d.x() * (q[1] - q[0]).y()) / det;
        if (b1 < -1e-9 || b2 < -1e-9 || b1 + b2 > 1 + 1e-9) continue;
        AtlasTexel& t = texels[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)];
        if (t.face == UINT32_MAX) t = {f, static_cast<float>(b1), static_cast<float>(b2)};
        else if (atlas.face_chart[t.face] != atlas.face_chart[f]) ++clashes;
      }
  }
  if (overlaps) *overlaps = clashes;
  return texels;
}

}  // namespace spax
