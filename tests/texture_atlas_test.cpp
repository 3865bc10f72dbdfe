// A reconstructed mesh's repairs and its texture atlas: slivers collapsed and touching sheets
// parted without opening the surface, the convex hull, Sander's stretch against its closed form,
// LSCM's isometry on a developable chart, and whole atlases of closed meshes: no texel claimed
// twice, every texel on one surface point, the texel count matching the area, stretch and use.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

#include "fit/atlas/chart_flattening.hpp"
#include "fit/atlas/texture_atlas.hpp"
#include "render/material/builtin_objects.hpp"
#include "render/surface/convex_hull.hpp"
#include "render/surface/mesh_repair.hpp"
#include "spectral/error.hpp"

using namespace spax;

namespace {

// An octahedron subdivided `levels` times onto the unit sphere, scaled to `radius` mm: closed.
TriangleMesh icosphere(int levels, float radius) {
  TriangleMesh m;
  m.positions = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      m.positions.push_back((m.positions[a] + m.positions[b]).normalized());
      return middle[key] = static_cast<std::uint32_t>(m.positions.size() - 1);
    };
    std::vector<std::array<std::uint32_t, 3>> faces;
    for (const auto& t : m.faces) {
      const std::uint32_t a = mid(t[0], t[1]), b = mid(t[1], t[2]), c = mid(t[2], t[0]);
      faces.push_back({t[0], a, c}), faces.push_back({a, t[1], b}), faces.push_back({c, b, t[2]}), faces.push_back({a, b, c});
    }
    m.faces = faces;
  }
  for (auto& p : m.positions) p *= radius;
  compute_vertex_normals(m);
  return m;
}

}  // namespace

TEST_CASE("collapsing a sliver keeps a closed mesh closed; removing it would open it") {
  TriangleMesh m = icosphere(2, 10);
  REQUIRE(closed_surface(m));
  const std::size_t faces = m.faces.size();
  // Split the edge (a, b) of faces (a, b, c) and (b, a, d) at a new vertex on top of a: two of
  // the four faces have zero area, as Poisson's marching cubes leaves them.
  const auto t = m.faces[0];
  const std::uint32_t a = t[0], b = t[1], c = t[2];
  std::size_t other = 0;
  for (std::size_t f = 1; f < m.faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.faces[f][k] == b && m.faces[f][(k + 1) % 3] == a) other = f;
  REQUIRE(other > 0);
  std::uint32_t d = 0;
  for (std::uint32_t v : m.faces[other])
    if (v != a && v != b) d = v;
  const auto mid = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(m.positions[a]);
  m.normals.push_back(m.normals[a]);
  m.faces[0] = {a, mid, c}, m.faces[other] = {b, mid, d};
  m.faces.push_back({mid, b, c}), m.faces.push_back({mid, a, d});
  REQUIRE(closed_surface(m));
  CHECK(collapse_degenerate_faces(m) == 2);
  CHECK(m.faces.size() == faces);
  CHECK(m.positions.size() == 66);
  CHECK(closed_surface(m));
  validate_mesh(m, "collapsed");
}

TEST_CASE("two closed sheets touching along an edge are parted into a closed manifold") {
  // Two tetrahedra sharing the edge (0, 1): that edge is in four faces.
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5f}, {0.5f, 1, 0.5f}, {-1, 0, 0.5f}, {-0.5f, -1, 0.5f}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {0, 4, 1}, {0, 1, 5}, {1, 4, 5}, {0, 5, 4}};
  // Orient each tetrahedron outward.
  for (auto& f : m.faces) {
    const Eigen::Vector3f n = (m.positions[f[1]] - m.positions[f[0]]).cross(m.positions[f[2]] - m.positions[f[0]]);
    const std::set<std::uint32_t> corners{f[0], f[1], f[2]};
    const bool second = corners.count(4) || corners.count(5);  // the tetrahedron's centroid is inside it
    const Eigen::Vector3f inside = second ? Eigen::Vector3f(-0.375f, -0.25f, 0.5f) : Eigen::Vector3f(0.375f, 0.25f, 0.5f);
    if (n.dot((m.positions[f[0]] + m.positions[f[1]] + m.positions[f[2]]) / 3 - inside) < 0) std::swap(f[1], f[2]);
  }
  CHECK_FALSE(closed_surface(m));
  CHECK(split_non_manifold(m) == 2);  // vertices 0 and 1 each get a copy
  CHECK(m.positions.size() == 8);
  CHECK(closed_surface(m));
}

TEST_CASE("the convex hull of a square's corners and inner points is the square, counter-clockwise") {
  const auto hull = convex_hull({{0, 0}, {1, 0}, {0.5, 0.5}, {1, 1}, {0, 1}, {0.2, 0.7}, {0.5, 0}});
  REQUIRE(hull.size() == 4);
  double area = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) area += hull[i].x() * hull[(i + 1) % 4].y() - hull[(i + 1) % 4].x() * hull[i].y();
  CHECK(area / 2 == Approx(1.0));
  CHECK(inside_convex(hull, {0.5, 0.5}));
  CHECK_FALSE(inside_convex(hull, {1.1, 0.5}));
}

TEST_CASE("Sander's stretch: 1 for an isometry, the closed form for a stretched map") {
  const Vec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 1, 0);
  const FaceStretch same = face_stretch(p0, p1, p2, {0, 0}, {1, 0}, {0, 1});
  CHECK(same.l2 == Approx(1.0).epsilon(1e-12));
  CHECK(same.linf == Approx(1.0).epsilon(1e-12));
  // The plane squeezed to half along u: the surface is stretched 2× along s, 1× along t.
  const FaceStretch squeezed = face_stretch(p0, p1, p2, {0, 0}, {0.5, 0}, {0, 1});
  CHECK(squeezed.l2 == Approx(std::sqrt((4.0 + 1.0) / 2)).epsilon(1e-12));
  CHECK(squeezed.linf == Approx(2.0).epsilon(1e-12));
}

TEST_CASE("LSCM flattens a developable chart (a quarter cylinder) isometrically") {
  TriangleMesh m;
  const int around = 24, up = 10;
  for (int j = 0; j <= up; ++j)
    for (int i = 0; i <= around; ++i) {
      const double a = 0.5 * M_PI * i / around;
      m.positions.emplace_back(static_cast<float>(20 * std::cos(a)), static_cast<float>(20 * std::sin(a)), static_cast<float>(2.0 * j));
    }
  std::vector<std::uint32_t> faces;
  for (int j = 0; j < up; ++j)
    for (int i = 0; i < around; ++i) {
      const auto v = static_cast<std::uint32_t>(j * (around + 1) + i), w = v + around + 1;
      m.faces.push_back({v, v + 1, w + 1}), m.faces.push_back({v, w + 1, w});
    }
  for (std::uint32_t f = 0; f < m.faces.size(); ++f) faces.push_back(f);
  const FlatChart chart = flatten_chart(m, faces);
  CHECK(chart.flipped == 0);
  double worst = 0;
  for (std::size_t k = 0; k < chart.faces.size(); ++k) {
    const auto& t = chart.faces[k];
    auto p = [&](int c) { return Vec3(m.positions[chart.vertices[t[static_cast<std::size_t>(c)]]].cast<double>()); };
    const FaceStretch s = face_stretch(p(0), p(1), p(2), chart.uv[t[0]], chart.uv[t[1]], chart.uv[t[2]]);
    worst = std::max(worst, std::abs(s.linf - 1));
  }
  // The facets are flat: the unrolled chart is exact up to the area scaling (1 here).
  CHECK(worst < 1e-6);
  // Its bounding rectangle: the arc (the facets' chord sum) by the height.
  const double arc = around * 2 * 20 * std::sin(0.25 * M_PI / around);
  CHECK(std::max(chart.size.x(), chart.size.y()) == Approx(arc).epsilon(1e-6));
  CHECK(std::min(chart.size.x(), chart.size.y()) == Approx(20.0).epsilon(1e-6));
}

namespace {

// The checks every atlas must pass, and its numbers.
void check_atlas(const TriangleMesh& mesh, const TextureAtlas& atlas, double max_stretch_l2, double min_use) {
  INFO("charts " << atlas.charts << ", " << atlas.width << " x " << atlas.height << ", L2 " << atlas.l2_stretch << ", use " << atlas.utilisation);
  REQUIRE(atlas.mesh.faces.size() == mesh.faces.size());
  std::size_t overlaps = 1;
  const std::vector<AtlasTexel> texels = atlas_texels(atlas, &overlaps);
  CHECK(overlaps == 0);
  CHECK(atlas.overlapping_texels == overlaps);
  // Every used texel's point is on its face, and each face's corners are the input's.
  std::size_t used = 0;
  for (const AtlasTexel& t : texels) {
    if (t.face == UINT32_MAX) continue;
    ++used;
    REQUIRE(t.b1 >= -1e-6f);
    REQUIRE(t.b2 >= -1e-6f);
    REQUIRE(t.b1 + t.b2 <= 1 + 1e-6f);
  }
  for (std::size_t f = 0; f < mesh.faces.size(); f += 97)
    for (int k = 0; k < 3; ++k) REQUIRE(atlas.source_vertex[atlas.mesh.faces[f][static_cast<std::size_t>(k)]] == mesh.faces[f][static_cast<std::size_t>(k)]);
  // A texel is pitch² of surface, so the used texels cover the surface's area (to the charts'
  // rims, where a texel's centre falls on one side or the other).
  CHECK(static_cast<double>(used) * atlas.pitch_mm * atlas.pitch_mm == Approx(mesh.surface_area()).epsilon(0.05));
  CHECK(used == atlas.texels);
  CHECK(atlas.l2_stretch <= max_stretch_l2);
  CHECK(atlas.utilisation >= min_use);
  // UVs in the image.
  for (const auto& uv : atlas.mesh.uvs) REQUIRE((uv.x() >= 0 && uv.x() <= 1 && uv.y() >= 0 && uv.y() <= 1));
}

}  // namespace

TEST_CASE("an atlas of a sphere: charts within the cone, low stretch, no texel twice") {
  const TriangleMesh sphere = icosphere(5, 20);  // 8192 faces
  AtlasOptions o;
  o.pitch_mm = 0.2;
  const TextureAtlas atlas = build_atlas(sphere, o);
  check_atlas(sphere, atlas, 1.02, 0.65);
  CHECK(atlas.charts >= 6);
  CHECK(atlas.charts <= 40);
}

TEST_CASE("an atlas of builtin:vase (handle, relief, thin lip)") {
  BuiltinObjectOptions bo;
  bo.resolution = 128;
  const Object vase = builtin_object("vase", bo);
  AtlasOptions o;
  o.pitch_mm = 0.3;
  const TextureAtlas atlas = build_atlas(*vase.mesh, o);
  // The truth's relief and lip make charts smaller than the sphere's, and use a little lower.
  check_atlas(*vase.mesh, atlas, 1.1, 0.6);
  CHECK(atlas.charts <= 200);
}

TEST_CASE("an atlas refuses what it cannot make") {
  const TriangleMesh sphere = icosphere(2, 20);
  AtlasOptions o;
  o.pitch_mm = 1e-4;
  CHECK_THROWS_AS(build_atlas(sphere, o), InputError);
  CHECK_THROWS_AS(build_atlas(TriangleMesh{}, AtlasOptions{}), InputError);
}
