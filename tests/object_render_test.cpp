// Whole objects in the renderer: a Lambert sphere against its closed form, the tile as a mesh
// against the tile as a heightfield, a shadow edge where geometry puts it, Embree's hits against
// analytic ray–triangle intersection, and the mesh checks.
#include <catch2/catch.hpp>

#include <cmath>

#include "render/material/builtin_materials.hpp"
#include "render/material/builtin_objects.hpp"
#include "render/material/object_surface.hpp"
#include "render/material/region_models.hpp"
#include "render/scene/renderer.hpp"
#include "render/surface/mesh_ray_caster.hpp"
#include "spectral/color_spaces.hpp"
#include "spectral/delta_e.hpp"
#include "spectral/error.hpp"
#include "spectral/illuminant.hpp"
#include "test_support.hpp"

using namespace spax;

namespace {

Light sun(double theta_deg, double phi_deg) {
  Light l;
  l.direction = spherical_direction(theta_deg * M_PI / 180, phi_deg * M_PI / 180);
  l.spd = illuminant_by_name("D65");
  return l;
}

// Where a ray meets a sphere first (nothing if it misses).
std::optional<Vec3> hit_sphere(const Ray& ray, const Vec3& centre, double radius) {
  const Vec3 d = ray.direction.normalized(), o = ray.origin - centre;
  const double b = o.dot(d), c = o.squaredNorm() - radius * radius, disc = b * b - c;
  if (disc < 0) return std::nullopt;
  return ray.origin + (-b - std::sqrt(disc)) * d;
}

}  // namespace

TEST_CASE("a Lambert sphere mesh under a directional light renders the analytic radiance to 1e-4") {
  BuiltinObjectOptions options;
  options.resolution = 512;
  Object sphere = builtin_object("sphere", options);
  sphere.appearance = per_region_appearance({&region_model("matte-white")});  // reflectance 0.8, no lobe
  Camera camera;
  camera.theta = 50 * M_PI / 180, camera.phi = 0.3, camera.width = camera.height = 160;
  const Light light = sun(35, 200);
  RenderOptions ro;
  ro.samples_per_pixel = 1;
  const RenderResult r = render(sphere, camera, {light}, ro);
  const CameraRays rays(camera, sphere.mesh->bounds());
  const Vec3 centre(0, 0, 20), view = spherical_direction(camera.theta, camera.phi);
  double worst = 0;
  std::size_t counted = 0, lit = 0;
  for (std::size_t py = 0; py < camera.height; ++py)
    for (std::size_t px = 0; px < camera.width; ++px) {
      const auto p = hit_sphere(rays.ray(px, py), centre, 20);
      const std::size_t i = py * camera.width + px;
      if (!p) continue;
      const Vec3 n = (*p - centre) / 20;
      if (n.dot(view) < 0.3) continue;  // the silhouette: mesh and sphere part there
      const double expected = 0.8 * std::max(0.0, n.dot(light.direction));
      worst = std::max(worst, std::abs(r.xyz[i].y() - expected));
      ++counted;
      lit += expected > 0.05;
    }
  INFO("worst |ΔY| " << worst << " over " << counted << " pixels, " << lit << " lit");
  CHECK(counted > 5000);
  CHECK(lit > 2500);
  CHECK(worst < 1e-4);
  // The reference white of an object: a diffuser facing the light, Y = 1.
  CHECK(r.white.y() == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("the tile as a mesh renders like the tile as a heightfield (mean ΔE00 below 0.05)") {
  BuiltinOptions tile_options;
  tile_options.resolution = 96;
  const Material tile = builtin_material("tile", tile_options);
  const Object mesh = object_from_heightfield(tile);
  for (const double view_theta : {0.0, 30.0}) {
    Camera camera;
    camera.theta = view_theta * M_PI / 180, camera.phi = 0.7, camera.width = camera.height = 192;
    const std::vector<Light> lights = {sun(40, 25)};
    const RenderResult a = render(tile, camera, lights), b = render(mesh, camera, lights);
    std::vector<float> de;
    for (std::size_t p = 0; p < a.xyz.size(); ++p) {
      if (a.texel[p] < 0 || b.texel[p] < 0) continue;
      de.push_back(static_cast<float>(delta_e_2000(xyz_to_lab(a.xyz[p].cast<double>(), a.white), xyz_to_lab(b.xyz[p].cast<double>(), a.white))));
    }
    std::sort(de.begin(), de.end());
    double mean = 0;
    for (float v : de) mean += v;
    mean /= static_cast<double>(de.size());
    INFO("view " << view_theta << "°: mean ΔE00 " << mean << ", median " << de[de.size() / 2] << ", p99 " << de[de.size() * 99 / 100] << " over " << de.size());
    CHECK(de.size() > 12000);
    CHECK(mean < 0.05);
    CHECK(de[de.size() / 2] < 0.01);  // away from edges the two surfaces agree closely
  }
}

TEST_CASE("on an object the spectral fast path equals band integration, and RGB mode and rays per pixel work as on a heightfield") {
  BuiltinObjectOptions options;
  options.resolution = 96;
  const Object vase = builtin_object("vase", options);
  Camera camera;
  camera.theta = 65 * M_PI / 180, camera.phi = -M_PI / 2, camera.width = camera.height = 64;
  Light point;
  point.kind = Light::Kind::Point, point.position = Vec3(150, -150, 200), point.spd = illuminant_by_name("F11"), point.intensity = 9e4;
  const std::vector<Light> lights = {sun(50, -60), point};
  RenderOptions fast, brute, rgb, aa;
  brute.mode = RenderMode::SpectralBruteForce;
  rgb.mode = RenderMode::Rgb;
  aa.samples_per_pixel = 4;
  const RenderResult a = render(vase, camera, lights, fast), b = render(vase, camera, lights, brute);
  const auto [worst, lit] = test::worst_relative_difference(a, b);
  INFO("worst relative difference " << worst << " over " << lit << " lit pixels");
  CHECK(lit > 800);
  CHECK(worst < 1e-5);
  // RGB mode: the same pixels hit, colours that differ (the vase is not grey) but not wildly.
  const RenderResult c = render(vase, camera, lights, rgb);
  double differ = 0;
  for (std::size_t p = 0; p < a.xyz.size(); ++p) {
    CHECK(c.texel[p] == a.texel[p]);
    if (a.texel[p] >= 0) differ = std::max(differ, double((c.xyz[p] - a.xyz[p]).norm()));
  }
  CHECK(differ > 1e-4);
  // Four rays per pixel: coverage between 0 and 1 on the silhouette only, the same image for
  // one thread or two.
  RenderOptions one = aa;
  one.threads = 1;
  const RenderResult d = render(vase, camera, lights, aa), e = render(vase, camera, lights, one);
  std::size_t partial = 0;
  for (std::size_t p = 0; p < d.xyz.size(); ++p) {
    CHECK(d.xyz[p] == e.xyz[p]);
    partial += d.coverage[p] > 0 && d.coverage[p] < 1;
  }
  CHECK(partial > 50);
}

TEST_CASE("a plate's shadow on the ground lands where geometry puts it") {
  // Ground: 100 mm square at z = 0; plate: 20 mm square at z = 20 (both matte white).
  auto mesh = std::make_shared<TriangleMesh>();
  auto quad = [&](double half, double z, std::uint16_t region) {
    const std::uint32_t b = static_cast<std::uint32_t>(mesh->positions.size());
    for (const auto& [x, y] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}})
      mesh->positions.emplace_back(static_cast<float>(half * x), static_cast<float>(half * y), static_cast<float>(z));
    mesh->faces.push_back({b, b + 1, b + 2});
    mesh->faces.push_back({b, b + 2, b + 3});
    mesh->face_region.insert(mesh->face_region.end(), 2, region);
  };
  quad(50, 0, 0);
  quad(10, 20, 1);
  compute_vertex_normals(*mesh);
  Object scene;
  scene.name = "plate over ground";
  scene.mesh = mesh;
  scene.region_names = {"ground", "plate"};
  scene.appearance = per_region_appearance({&region_model("matte-white"), &region_model("matte-white")});
  const Light light = sun(45, 0);  // toward +x: the shadow falls 20 mm toward −x
  Camera camera;
  camera.width = camera.height = 200;
  const RenderResult r = render(scene, camera, {light});
  const CameraRays rays(camera, mesh->bounds());
  const double pixel = 100.0 * 1.02 / 200;  // mm per pixel
  std::size_t in_shadow = 0, lit = 0;
  for (std::size_t py = 0; py < camera.height; ++py)
    for (std::size_t px = 0; px < camera.width; ++px) {
      const Ray ray = rays.ray(px, py);
      const Vec3 g = ray.origin - ray.origin.z() / ray.direction.z() * ray.direction;  // on the ground
      const std::size_t i = py * camera.width + px;
      if (std::abs(g.x()) > 49 || std::abs(g.y()) > 49) continue;
      if (std::abs(g.x()) < 10 + pixel && std::abs(g.y()) < 10 + pixel) continue;  // the plate itself, seen from above
      // The shadow: the plate moved by −20 mm in x. Pixels clear of its edge by a pixel are decided.
      const double dx = std::max(std::abs(g.x() + 20) - 10, std::abs(g.y()) - 10);
      if (dx < -pixel) {
        CHECK(r.xyz[i].y() == 0.0f);
        ++in_shadow;
      } else if (dx > pixel) {
        CHECK(r.xyz[i].y() == Approx(0.8 * std::cos(M_PI / 4)).epsilon(1e-5));
        ++lit;
      }
    }
  CHECK(in_shadow > 1000);
  CHECK(lit > 20000);
}

TEST_CASE("Embree's hits agree with the analytic ray–triangle intersection, with ray masks set") {
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {10, 0, 1}, {0, 10, 2}};
  mesh.faces = {{0, 1, 2}};
  compute_vertex_normals(mesh);
  const MeshRayCaster caster(mesh);
  for (const auto& [b1, b2] : {std::pair{0.2, 0.3}, std::pair{0.7, 0.1}, std::pair{0.05, 0.9}}) {
    const Vec3 target = (1 - b1 - b2) * Vec3(0, 0, 0) + b1 * Vec3(10, 0, 1) + b2 * Vec3(0, 10, 2);
    const Ray ray{Vec3(3, -4, 50), (target - Vec3(3, -4, 50))};
    const auto hit = caster.intersect(ray, 0, INFINITY);
    REQUIRE(hit);
    CHECK(hit->t == Approx(1.0).epsilon(1e-5));
    CHECK(hit->b1 == Approx(b1).margin(1e-5));
    CHECK(hit->b2 == Approx(b2).margin(1e-5));
    CHECK((hit->position - target).norm() < 1e-4);
    CHECK(caster.occluded(ray, 0, 2.0));
    CHECK_FALSE(caster.occluded(ray, 0, 0.99));
  }
  CHECK_FALSE(caster.intersect({Vec3(20, 20, 50), Vec3(0, 0, -1)}, 0, INFINITY));
}

TEST_CASE("the closest point of a mesh: the sphere's distance within its facets' sag") {
  // 256 segments, cells 0.0245 rad a side: a facet lies within R ρ²/2 ≈ 4 µm of the sphere, ρ its circumradius angle.
  const Object sphere = builtin_object("sphere");
  const MeshRayCaster caster(*sphere.mesh);
  const Vec3 centre(0, 0, 20);
  for (int i = 0; i < 200; ++i) {
    const Vec3 d = spherical_direction(0.1 + 3.0 * i / 200, 0.7 * i);
    const double r = 5 + 0.2 * i;  // inside and outside the 20 mm sphere
    const Vec3 p = centre + r * d;
    const auto c = caster.closest_point(p, 100);
    REQUIRE(c);
    CHECK(std::abs(c->distance - std::abs(r - 20)) < 4e-3);
    CHECK(std::abs((c->point - centre).norm() - 20) < 4e-3);
  }
  CHECK_FALSE(caster.closest_point(centre + Vec3(0, 0, 50), 10));  // 30 mm away: nothing within 10
}

TEST_CASE("bad meshes are refused with the element named") {
  TriangleMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  CHECK_NOTHROW(validate_mesh(m, "m"));
  TriangleMesh none = m;
  none.faces.clear();
  CHECK_THROWS_WITH(validate_mesh(none, "m"), Catch::Contains("no faces"));
  TriangleMesh nan = m;
  nan.positions[1].x() = NAN;
  CHECK_THROWS_WITH(validate_mesh(nan, "m"), Catch::Contains("vertex 1 has a non-finite position"));
  TriangleMesh range = m;
  range.faces[0][2] = 7;
  CHECK_THROWS_WITH(validate_mesh(range, "m"), Catch::Contains("face 0 uses vertex 7 of 3"));
  TriangleMesh flat = m;
  flat.positions[2] = {2, 0, 0};
  CHECK_THROWS_WITH(validate_mesh(flat, "m"), Catch::Contains("face 0") && Catch::Contains("degenerate"));
  TriangleMesh repeated = m;
  repeated.faces[0] = {0, 1, 1};
  CHECK_THROWS_WITH(validate_mesh(repeated, "m"), Catch::Contains("degenerate"));
}

TEST_CASE("the vase is what its description says") {
  const Object vase = builtin_object("vase");
  const TriangleMesh::Box box = vase.mesh->bounds();
  INFO("box " << box.low.transpose() << " – " << box.high.transpose());
  CHECK(box.low.z() == Approx(0).margin(1e-6));
  CHECK(box.high.z() == Approx(78.75).margin(0.01));  // about 80 mm tall
  CHECK(box.high.x() > 45);                            // the handle reaches out
  CHECK(vase.region_names == std::vector<std::string>{"foot", "body", "relief-band", "rim", "inside", "handle"});
  CHECK_NOTHROW(validate_object(vase));
  // The rim's tangent runs along the circumference: ⊥ to the radius and to z.
  const TriangleMesh& m = *vase.mesh;
  std::size_t rim = 0;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    if (m.face_region[f] != 3) continue;
    const Eigen::Vector3f p = m.positions[m.faces[f][0]], t = m.tangents[m.faces[f][0]];
    CHECK(std::abs(t.dot(Eigen::Vector3f(p.x(), p.y(), 0).normalized())) < 1e-3f);
    ++rim;
  }
  CHECK(rim > 1000);
  // Sub-millimetre relief: the band's radius varies by 0.3–0.6 mm around the circumference.
  double low = INFINITY, high = 0;
  for (const Eigen::Vector3f& p : m.positions)
    if (std::abs(p.z() - 41) < 0.05f && std::abs(p.x()) + std::abs(p.y()) > 20) {
      const double r = std::hypot(p.x(), p.y());
      low = std::min(low, r), high = std::max(high, r);
    }
  CHECK(high - low > 0.3);
  CHECK(high - low < 1.0);
}
