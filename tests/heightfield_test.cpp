#include <catch2/catch.hpp>

#include <random>

#include "render/surface/heightfield.hpp"

using namespace spax;

namespace {
Heightfield sampled(std::size_t n, double pitch, double (*f)(double, double)) {
  std::vector<float> h(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) h[j * n + i] = static_cast<float>(f(i * pitch, j * pitch));
  return Heightfield(n, n, pitch, std::move(h));
}
double plane(double x, double y) { return 0.25 * x - 0.125 * y + 3.0; }  // exact in float at pitch 0.5
double bumps(double x, double y) { return 2.0 * std::sin(0.3 * x) * std::cos(0.2 * y) + 0.5 * std::sin(1.7 * x + y); }
}  // namespace

TEST_CASE("rays hit a planar heightfield exactly where they hit the plane") {
  // Heights are floats; the plane's values at the samples are exact in float for this pitch.
  const Heightfield hf = sampled(65, 0.5, plane);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 target(2 + 28 * u(rng), 2 + 28 * u(rng), 0);
    const Vec3 dir = -spherical_direction(std::acos(0.2 + 0.8 * u(rng)), 2 * M_PI * u(rng));
    const Vec3 target_on_plane(target.x(), target.y(), plane(target.x(), target.y()));
    const Vec3 origin = target_on_plane - 40.0 * dir;
    const auto hit = hf.intersect({origin, dir}, 0, 1e9);
    REQUIRE(hit);
    // The first hit along the ray: the plane itself, unless the ray enters from outside its box.
    const double t_plane = 40.0;
    const Vec3 p = origin + t_plane * dir;
    if (p.x() >= 0 && p.x() <= hf.extent_x() && p.y() >= 0 && p.y() <= hf.extent_y()) CHECK(hit->t == Approx(t_plane).epsilon(1e-9));
    CHECK(hit->position.z() == Approx(plane(hit->position.x(), hit->position.y())).margin(1e-6));
  }
}

TEST_CASE("max-mip traversal finds the same first hit as brute-force marching") {
  const Heightfield hf = sampled(97, 0.25, bumps);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  int hits = 0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 origin(24 * u(rng), 24 * u(rng), 6.0);
    const Vec3 dir = -spherical_direction(std::acos(0.15 + 0.85 * u(rng)), 2 * M_PI * u(rng));
    const auto hit = hf.intersect({origin, dir}, 0, 1e9);
    // March in small steps and refine the first sign change of ray height − surface height.
    double t_ref = -1, prev_t = 0;
    auto gap = [&](double t) {
      const Vec3 p = origin + t * dir;
      return p.z() - hf.height_at(p.x() / hf.pitch(), p.y() / hf.pitch());
    };
    for (double t = 0; t < 60; t += 0.002) {
      const Vec3 p = origin + t * dir;
      if (p.x() < 0 || p.y() < 0 || p.x() > hf.extent_x() || p.y() > hf.extent_y()) {
        if (t > 0 && prev_t > 0) break;
        prev_t = t;
        continue;
      }
      if (gap(t) <= 0) {
        double lo = prev_t, hi = t;
        for (int b = 0; b < 60; ++b) (gap(0.5 * (lo + hi)) > 0 ? lo : hi) = 0.5 * (lo + hi);
        t_ref = hi;
        break;
      }
      prev_t = t;
    }
    if (t_ref < 0) {
      CHECK_FALSE(hit);
      continue;
    }
    REQUIRE(hit);
    CHECK(hit->t == Approx(t_ref).margin(1e-6));
    ++hits;
  }
  CHECK(hits > 200);  // the rest leave the box or start over the edge
}

TEST_CASE("a sphere cap: hits and normals within the discretisation error") {
  const double R = 10.0;
  const Heightfield hf = sampled(201, 0.05, [](double x, double y) {
    const double dx = x - 5, dy = y - 5, r2 = dx * dx + dy * dy;
    return r2 < 100.0 ? std::sqrt(100.0 - r2) - 6.0 : 0.0;
  });
  for (double theta : {0.0, 0.3, 0.6}) {
    const Vec3 dir = -spherical_direction(theta, 1.0);
    const Vec3 origin = Vec3(5, 5, 4) - 30.0 * dir;  // aimed at the top of the sphere
    const auto hit = hf.intersect({origin, dir}, 0, 1e9);
    REQUIRE(hit);
    // Analytic ray-sphere (centre (5, 5, −6)).
    const Vec3 oc = origin - Vec3(5, 5, -6);
    const double b = oc.dot(dir), c = oc.squaredNorm() - R * R;
    const double t = -b - std::sqrt(b * b - c);
    CHECK(hit->t == Approx(t).margin(2e-3));  // bilinear patches under a chord: O(pitch²/R)
    const Vec3 n = hf.normal_at(hit->u, hit->v), exact = (hit->position - Vec3(5, 5, -6)).normalized();
    CHECK(std::acos(std::min(1.0, n.dot(exact))) < 0.01);
  }
}

TEST_CASE("shadows: a wall casts one") {
  std::vector<float> h(21 * 21, 0.f);
  for (std::size_t j = 0; j < 21; ++j) h[j * 21 + 10] = 5.f;  // a ridge along x = 10
  const Heightfield hf(21, 21, 1.0, h);
  const Vec3 to_light = spherical_direction(60 * M_PI / 180, 0.0);  // light from +x, low
  CHECK(hf.occluded({Vec3(7, 10, 1e-4), to_light}, 1e-4, 1e9));      // behind the ridge
  CHECK_FALSE(hf.occluded({Vec3(15, 10, 1e-4), to_light}, 1e-4, 1e9));  // in front of it
}

TEST_CASE("a ray straight up to a light at infinity leaves the surface unshadowed") {
  // A directional light overhead: the ray meets no cell boundary, so it ends only at t = ∞, and
  // the patch's tolerance must not grow with that end (it did: every pixel came out shadowed).
  const Heightfield hf = sampled(33, 0.5, bumps);
  for (const Vec3 p : {Vec3(3.3, 4.1, 0), Vec3(8.0, 8.0, 0), Vec3(0.2, 15.7, 0)}) {
    const double z = hf.height_at(p.x() / 0.5, p.y() / 0.5);
    CHECK_FALSE(hf.occluded({Vec3(p.x(), p.y(), z + 1e-4), Vec3::UnitZ()}, 1e-4, INFINITY));
    // and straight down from above it still hits the surface, where it is
    const auto hit = hf.intersect({Vec3(p.x(), p.y(), 50), -Vec3::UnitZ()}, 0, INFINITY);
    REQUIRE(hit);
    CHECK(hit->position.z() == Approx(z).margin(1e-6));
  }
}
