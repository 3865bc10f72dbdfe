#include "fit/light_dome/sphere_in_image.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "spectral/error.hpp"

namespace spax {
namespace {

double principal_x(const SphereInImage& s) { return s.camera.cx.value_or(0.5 * static_cast<double>(s.width)); }
double principal_y(const SphereInImage& s) { return s.camera.cy.value_or(0.5 * static_cast<double>(s.height)); }

Eigen::Vector3d pinhole_ray(const SphereInImage& s, double px, double py) {
  return Eigen::Vector3d((px - principal_x(s)) / s.camera.focal_px, -(py - principal_y(s)) / s.camera.focal_px, -1).normalized();
}

// Orthographic: the circle (cx, cy, r) through the points, algebraically (Kåsa) and then by
// Gauss–Newton on the geometric distances.
Eigen::Vector3d fit_circle(const std::vector<Eigen::Vector2d>& p) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(p.size()), 3);
  Eigen::VectorXd b(a.rows());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = p[i].x(), a(r, 1) = p[i].y(), a(r, 2) = 1, b(r) = -p[i].squaredNorm();
  }
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
  Eigen::Vector3d c(-def[0] / 2, -def[1] / 2, 0);
  c[2] = std::sqrt(std::max(c[0] * c[0] + c[1] * c[1] - def[2], 0.0));
  for (int it = 0; it < 20; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const Eigen::Vector2d& q : p) {
      const Eigen::Vector2d d = q - c.head<2>();
      const double dist = std::max(d.norm(), 1e-12);
      const Eigen::Vector3d j(-d.x() / dist, -d.y() / dist, -1);
      jtj += j * j.transpose(), jtr += j * (dist - c[2]);
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    c += step;
    if (step.norm() < 1e-9) break;
  }
  return c;
}

// Pinhole: the cone of rays r with r · w = 1 (axis w / |w|, cos of the half-angle 1 / |w|).
Eigen::Vector3d fit_cone(const std::vector<Eigen::Vector3d>& rays) {
  Eigen::Matrix3d n = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& r : rays) n += r * r.transpose(), rhs += r;
  return n.ldlt().solve(rhs);
}

}  // namespace

void SphereInImage::ray(double px, double py, Eigen::Vector3d& origin, Eigen::Vector3d& direction) const {
  if (camera.pinhole) {
    origin = Eigen::Vector3d::Zero(), direction = pinhole_ray(*this, px, py);
  } else {
    origin = Eigen::Vector3d(px, -py, centre.z() + 2 * radius), direction = -Eigen::Vector3d::UnitZ();
  }
}

std::optional<Eigen::Vector3d> SphereInImage::normal_at(double px, double py) const {
  Eigen::Vector3d o, d;
  ray(px, py, o, d);
  const Eigen::Vector3d oc = o - centre;
  const double b = d.dot(oc), disc = b * b - (oc.squaredNorm() - radius * radius);
  if (!(disc >= 0)) return std::nullopt;
  const Eigen::Vector3d hit = o + (-b - std::sqrt(disc)) * d;
  return ((hit - centre) / radius).normalized();
}

std::optional<Eigen::Vector3d> SphereInImage::mirror_direction_at(double px, double py) const {
  const std::optional<Eigen::Vector3d> n = normal_at(px, py);
  if (!n) return std::nullopt;
  Eigen::Vector3d o, d;
  ray(px, py, o, d);
  const Eigen::Vector3d v = -d;  // toward the camera
  return (2 * n->dot(v) * *n - v).normalized();
}

bool SphereInImage::inside(std::size_t x, std::size_t y, double margin_px) const {
  const double px = static_cast<double>(x) + 0.5, py = static_cast<double>(y) + 0.5;
  if (!camera.pinhole) return std::hypot(px - image_x, py - image_y) < image_radius_px - margin_px;
  const Eigen::Vector3d axis = centre.normalized();
  const double half_angle = std::asin(std::min(1.0, radius / centre.norm()));
  return std::acos(std::clamp(pinhole_ray(*this, px, py).dot(axis), -1.0, 1.0)) < half_angle - margin_px / camera.focal_px;
}

std::vector<Eigen::Vector2d> mask_edge(const GreyImage& mask) {
  float top = 0;
  for (float v : mask.values) top = std::max(top, v);
  std::vector<Eigen::Vector2d> edge;
  if (!(top > 0)) return edge;
  const float level = 0.5f * top;
  auto crossing = [&](std::size_t x0, std::size_t y0, std::size_t x1, std::size_t y1) {
    const float a = mask.at(x0, y0), b = mask.at(x1, y1);
    if ((a >= level) == (b >= level)) return;
    const double t = (a - level) / static_cast<double>(a - b);  // 0 at (x0, y0), 1 at (x1, y1)
    const Eigen::Vector2d p0(static_cast<double>(x0) + 0.5, static_cast<double>(y0) + 0.5), p1(static_cast<double>(x1) + 0.5, static_cast<double>(y1) + 0.5);
    edge.push_back(p0 + t * (p1 - p0));
  };
  for (std::size_t y = 0; y < mask.height; ++y)
    for (std::size_t x = 0; x < mask.width; ++x) {
      if (x + 1 < mask.width) crossing(x, y, x + 1, y);
      if (y + 1 < mask.height) crossing(x, y, x, y + 1);
    }
  return edge;
}

SphereInImage sphere_from_mask(const GreyImage& mask, const SphereCamera& camera, const std::string& name) {
  const std::vector<Eigen::Vector2d> edge = mask_edge(mask);
  if (edge.size() < 12) throw InputError(name + ": the sphere mask is empty or has no edge inside the image");
  return sphere_from_edge(edge, mask.width, mask.height, camera, name, "the sphere mask");
}

SphereInImage sphere_from_edge(const std::vector<Eigen::Vector2d>& edge, std::size_t width, std::size_t height, const SphereCamera& camera,
                               const std::string& name, const std::string& what) {
  SphereInImage s;
  s.width = width, s.height = height, s.camera = camera;
  // Fit, then refit without the points far off (a speck or a notch may be 5 % of the edge).
  std::vector<Eigen::Vector2d> use = edge;
  std::vector<double> distance(edge.size());
  double tolerance = 0;
  for (int round = 0; round < 3; ++round) {
    if (!camera.pinhole) {
      const Eigen::Vector3d c = fit_circle(use);
      s.image_x = c[0], s.image_y = c[1], s.image_radius_px = c[2];
      s.radius = c[2], s.centre = Eigen::Vector3d(c[0], -c[1], 0);
      for (std::size_t i = 0; i < edge.size(); ++i) distance[i] = std::abs((edge[i] - Eigen::Vector2d(c[0], c[1])).norm() - c[2]);
    } else {
      std::vector<Eigen::Vector3d> rays;
      for (const Eigen::Vector2d& p : use) rays.push_back(pinhole_ray(s, p.x(), p.y()));
      const Eigen::Vector3d w = fit_cone(rays);
      const Eigen::Vector3d axis = w.normalized();
      const double half_angle = std::acos(std::clamp(1 / w.norm(), -1.0, 1.0));
      if (!(half_angle > 0) || !(axis.z() < 0))
        throw InputError(name + ": " + what + "'s edge fits no sphere in front of the pinhole camera (check --camera's focal length)");
      s.radius = 1, s.centre = axis / std::sin(half_angle);
      s.image_x = principal_x(s) + camera.focal_px * axis.x() / -axis.z(), s.image_y = principal_y(s) - camera.focal_px * axis.y() / -axis.z();
      s.image_radius_px = camera.focal_px * std::tan(half_angle);
      for (std::size_t i = 0; i < edge.size(); ++i)
        distance[i] = camera.focal_px * std::abs(std::acos(std::clamp(pinhole_ray(s, edge[i].x(), edge[i].y()).dot(axis), -1.0, 1.0)) - half_angle);
    }
    tolerance = std::max(1.5, 0.02 * s.image_radius_px);
    use.clear();
    for (std::size_t i = 0; i < edge.size(); ++i)
      if (distance[i] <= tolerance) use.push_back(edge[i]);
    if (use.size() < 12) break;
  }
  std::size_t off = 0;
  double sum2 = 0;
  for (double d : distance) off += d > tolerance, sum2 += d * d;
  s.edge_points = edge.size(), s.edge_rms_px = std::sqrt(sum2 / static_cast<double>(edge.size()));
  const double off_fraction = static_cast<double>(off) / static_cast<double>(edge.size());
  if (!(s.image_radius_px > 2) || off_fraction > 0.05) {
    char text[320];
    std::snprintf(text, sizeof text, ": %s is not a disc: %.0f %% of its edge is more than %.1f px from the best circle (centre %.1f, %.1f, radius %.1f px)",
                  what.c_str(), 100 * off_fraction, tolerance, s.image_x, s.image_y, s.image_radius_px);
    throw InputError(name + text);
  }
  return s;
}

}  // namespace spax
