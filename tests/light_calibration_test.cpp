// The sphere in an image and the light calibration on it, against closed forms: an antialiased
// disc's circle, a pinhole sphere's cone, the mirror law, and a highlight placed at a known
// normal.
#include <catch2/catch.hpp>

#include <cmath>

#include "fit/light_dome/light_calibration.hpp"
#include "fit/light_dome/sphere_in_image.hpp"
#include "spectral/error.hpp"

using namespace spax;

namespace {

// Coverage of the disc (cx, cy, r) per pixel, 16 × 16 samples each.
GreyImage disc_mask(std::size_t w, std::size_t h, double cx, double cy, double r) {
  GreyImage m{w, h, std::vector<float>(w * h, 0.0f)};
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      int in = 0;
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) in += std::hypot(static_cast<double>(x) + (i + 0.5) / 16 - cx, static_cast<double>(y) + (j + 0.5) / 16 - cy) < r;
      m.values[y * w + x] = static_cast<float>(in / 256.0);
    }
  return m;
}

double degrees_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

TEST_CASE("an antialiased disc mask gives its circle to a hundredth of a pixel") {
  const SphereInImage s = sphere_from_mask(disc_mask(120, 100, 57.3, 48.9, 31.7), SphereCamera{}, "disc");
  CHECK(s.image_x == Approx(57.3).margin(0.01));
  CHECK(s.image_y == Approx(48.9).margin(0.01));
  CHECK(s.image_radius_px == Approx(31.7).margin(0.01));
  CHECK(s.edge_rms_px < 0.05);
}

TEST_CASE("the mirror direction's half vector with the view is the sphere's normal") {
  const SphereInImage ortho = sphere_from_mask(disc_mask(120, 100, 57.3, 48.9, 31.7), SphereCamera{}, "disc");
  SphereCamera pin;
  pin.pinhole = true, pin.focal_px = 200;
  const SphereInImage pinhole = sphere_from_mask(disc_mask(120, 100, 57.3, 48.9, 31.7), pin, "disc");
  for (const SphereInImage* s : {&ortho, &pinhole})
    for (double px : {45.2, 57.3, 70.1})
      for (double py : {40.3, 55.8}) {
        const auto n = s->normal_at(px, py);
        const auto l = s->mirror_direction_at(px, py);
        REQUIRE(n);
        REQUIRE(l);
        Eigen::Vector3d o, d;
        s->ray(px, py, o, d);
        CHECK(degrees_between((*l - d).normalized(), *n) < 1e-9);  // (l + v) ∥ n, v = −d
      }
  CHECK_FALSE(ortho.normal_at(57.3 + 32, 48.9));
}

TEST_CASE("a pinhole sphere's silhouette fits the cone of rays tangent to it") {
  // A unit sphere at C seen from the origin through f = 150 px, principal point (80, 60): its
  // silhouette is the set of rays at angle asin(1 / |C|) from C's direction.
  const Eigen::Vector3d c(1.2, -0.7, -6.0);
  SphereCamera cam;
  cam.pinhole = true, cam.focal_px = 150, cam.cx = 80, cam.cy = 60;
  const std::size_t w = 160, h = 120;
  GreyImage m{w, h, std::vector<float>(w * h, 0.0f)};
  const double cos_half = std::cos(std::asin(1 / c.norm()));
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      int in = 0;
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
          const Eigen::Vector3d r((static_cast<double>(x) + (i + 0.5) / 8 - 80) / 150, -(static_cast<double>(y) + (j + 0.5) / 8 - 60) / 150, -1);
          in += r.normalized().dot(c.normalized()) > cos_half;
        }
      m.values[y * w + x] = static_cast<float>(in / 64.0);
    }
  const SphereInImage s = sphere_from_mask(m, cam, "cone");
  CHECK(degrees_between(s.centre, c) < 0.01);
  CHECK(s.centre.norm() == Approx(c.norm()).epsilon(0.005));  // the distance in radii, from the half-angle
}

TEST_CASE("a highlight at a known normal gives the light its mirror direction") {
  const std::size_t w = 120, h = 100;
  const SphereInImage s = sphere_from_mask(disc_mask(w, h, 57.3, 48.9, 31.7), SphereCamera{}, "disc");
  const Eigen::Vector3d light = Eigen::Vector3d(0.4, -0.3, 0.85).normalized();
  // A Gaussian highlight (σ 1.5 px) where the mirror direction is the light's, clipped at 1,
  // and a dimmer second one elsewhere, over a background that brightens upward.
  const Eigen::Vector3d n = (light + Eigen::Vector3d::UnitZ()).normalized();
  const double hx = 57.3 + 31.7 * n.x(), hy = 48.9 - 31.7 * n.y();
  GreyImage im{w, h, std::vector<float>(w * h, 0.0f)};
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const double px = static_cast<double>(x) + 0.5, py = static_cast<double>(y) + 0.5;
      const double v = 3 * std::exp(-(std::pow(px - hx, 2) + std::pow(py - hy, 2)) / (2 * 1.5 * 1.5)) +
                       0.8 * std::exp(-(std::pow(px - 45, 2) + std::pow(py - 60, 2)) / (2 * 1.5 * 1.5)) + 0.02 + 0.0002 * (100 - py);
      im.values[y * w + x] = static_cast<float>(std::min(v, 1.0));
    }
  const Highlight hl = find_highlight(im, s, "highlight");
  CHECK(degrees_between(hl.direction, light) < 0.05);
  CHECK(hl.blobs == 2);
  CHECK(hl.clipped > 0);

  GreyImage dark{w, h, std::vector<float>(w * h, 0.02f)};
  CHECK_THROWS_WITH(find_highlight(dark, s, "dark.png"), Catch::Contains("dark.png: no highlight on the sphere"));
}

TEST_CASE("a mask that is not a disc is refused, naming it") {
  GreyImage square{100, 100, std::vector<float>(100 * 100, 0.0f)};
  for (std::size_t y = 20; y < 80; ++y)
    for (std::size_t x = 20; x < 80; ++x) square.values[y * 100 + x] = 1;
  CHECK_THROWS_WITH(sphere_from_mask(square, SphereCamera{}, "square.png"), Catch::Contains("square.png: the sphere mask is not a disc"));
  CHECK_THROWS_WITH(sphere_from_mask(GreyImage{10, 10, std::vector<float>(100, 0.0f)}, SphereCamera{}, "empty.png"),
                    Catch::Contains("empty.png: the sphere mask is empty"));
}

TEST_CASE("a matte white sphere gives the light's intensity, its own highlight and shadow ignored") {
  const std::size_t w = 120, h = 100;
  const GreyImage mask = disc_mask(w, h, 57.3, 48.9, 31.7);
  const WhiteTarget target = white_target(mask, SphereCamera{}, "white.png");
  REQUIRE(target.is_sphere);
  const Eigen::Vector3d light = Eigen::Vector3d(-0.5, 0.2, 0.8).normalized();
  const double intensity = 0.63;
  GreyImage im{w, h, std::vector<float>(w * h, 0.0f)};
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x)
      if (const auto n = target.sphere.normal_at(static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5)) {
        const Eigen::Vector3d half = (light + Eigen::Vector3d::UnitZ()).normalized();
        const double gloss = 0.5 * std::pow(std::max(0.0, n->dot(half)), 200);  // a small sheen on the target
        im.values[y * w + x] = static_cast<float>(intensity * std::max(0.0, n->dot(light)) + gloss);
      }
  CHECK(white_intensity(target, im, light, "white.png") == Approx(intensity).epsilon(0.005));
  // A card (not a disc) facing the camera: value / cos θi with cos θi = l_z.
  GreyImage card{w, h, std::vector<float>(w * h, 0.0f)}, lit{w, h, std::vector<float>(w * h, 0.0f)};
  for (std::size_t y = 10; y < 30; ++y)
    for (std::size_t x = 10; x < 50; ++x) card.values[y * w + x] = 1, lit.values[y * w + x] = static_cast<float>(intensity * light.z());
  const WhiteTarget flat = white_target(card, SphereCamera{}, "card.png");
  CHECK_FALSE(flat.is_sphere);
  CHECK(white_intensity(flat, lit, light, "card.png") == Approx(intensity).epsilon(1e-6));
}
