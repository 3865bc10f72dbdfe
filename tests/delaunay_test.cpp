#include <catch2/catch.hpp>

#include <random>

#include "fit/geometry/delaunay.hpp"
#include "spectral/error.hpp"

using namespace spax;

namespace {
double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}
}  // namespace

TEST_CASE("Delaunay: empty circumcircles, Euler's count, counter-clockwise triangles") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-50, 50);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 400; ++i) points.emplace_back(u(rng), u(rng));
  const DelaunayTriangulation d(points);
  // Convex hull size by gift wrapping, for T = 2n − 2 − h.
  std::size_t hull = 0;
  {
    std::size_t start = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
      if (points[i].x() < points[start].x()) start = i;
    std::size_t p = start;
    do {
      std::size_t q = (p + 1) % points.size();
      for (std::size_t r = 0; r < points.size(); ++r)
        if (orient(points[p], points[q], points[r]) < 0) q = r;
      p = q, ++hull;
    } while (p != start && hull <= points.size());
  }
  CHECK(d.triangles().size() == 2 * points.size() - 2 - hull);
  for (const auto& t : d.triangles()) {
    const Eigen::Vector2d &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
    REQUIRE(orient(a, b, c) > 0);
    // Circumcentre and radius; no other point strictly inside.
    const double dd = 2 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
    const Eigen::Vector2d centre((a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) + c.squaredNorm() * (a.y() - b.y())) / dd,
                                 (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) + c.squaredNorm() * (b.x() - a.x())) / dd);
    const double r = (a - centre).norm();
    for (const auto& p : points) CHECK((p - centre).norm() >= r * (1 - 1e-9));
  }
}

TEST_CASE("Delaunay: linear interpolation reproduces a plane; outside the hull is −1; bad input") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 10);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(u(rng), u(rng));
  // A regular grid too (many cocircular quadruples), mixed in.
  for (int y = 0; y <= 10; ++y)
    for (int x = 0; x <= 10; ++x) points.emplace_back(x, y);
  const DelaunayTriangulation d(points);
  auto plane = [](const Eigen::Vector2d& p) { return 0.3 * p.x() - 0.7 * p.y() + 2; };
  long hint = 0;
  for (double y = 0.05; y < 10; y += 0.37)
    for (double x = 0.05; x < 10; x += 0.41) {
      const Eigen::Vector2d q(x, y);
      const long t = d.locate(q, hint);
      REQUIRE(t >= 0);
      hint = t;
      const Eigen::Vector3d w = d.barycentric(t, q);
      CHECK(w.minCoeff() >= -1e-9);
      const auto& v = d.triangles()[static_cast<std::size_t>(t)];
      CHECK(w[0] * plane(points[v[0]]) + w[1] * plane(points[v[1]]) + w[2] * plane(points[v[2]]) == Approx(plane(q)).margin(1e-9));
    }
  CHECK(d.locate({-1, 5}) == -1);
  CHECK(d.locate({5, 10.5}) == -1);
  CHECK_THROWS_AS(DelaunayTriangulation({{0, 0}, {1, 1}}), InputError);
  CHECK_THROWS_WITH(DelaunayTriangulation({{0, 0}, {1, 1}, {2, 2}, {3, 3}}), Catch::Matchers::Contains("one line"));
}
