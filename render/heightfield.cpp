#include "render/heightfield.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace spax {

Heightfield::Heightfield(std::size_t width, std::size_t height, double pitch_mm, std::vector<float> heights_mm)
    : width_(width), height_(height), pitch_(pitch_mm), heights_(std::move(heights_mm)) {
  if (width < 2 || height < 2) throw std::invalid_argument("Heightfield needs at least 2 × 2 samples");
  if (heights_.size() != width * height) throw std::invalid_argument("Heightfield: size mismatch");
  const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  min_ = *lo, max_ = *hi;

  normals_.resize(width * height);
  for (std::size_t j = 0; j < height; ++j)
    for (std::size_t i = 0; i < width; ++i) {
      const std::size_t i0 = i > 0 ? i - 1 : i, i1 = std::min(i + 1, width - 1);
      const std::size_t j0 = j > 0 ? j - 1 : j, j1 = std::min(j + 1, height - 1);
      const double dzdx = (at(i1, j) - at(i0, j)) / (pitch_ * static_cast<double>(i1 - i0));
      const double dzdy = (at(i, j1) - at(i, j0)) / (pitch_ * static_cast<double>(j1 - j0));
      normals_[j * width + i] = Vec3(-dzdx, -dzdy, 1.0).normalized();
    }

  // Level 0: one node per cell (the square between four samples); then 2×2 → 1 until 1 × 1.
  std::size_t w = width - 1, h = height - 1;
  std::vector<float> cells(w * h);
  for (std::size_t j = 0; j < h; ++j)
    for (std::size_t i = 0; i < w; ++i)
      cells[j * w + i] = std::max({at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
  levels_.push_back(std::move(cells));
  level_width_.push_back(w);
  level_height_.push_back(h);
  while (w > 1 || h > 1) {
    const std::size_t nw = (w + 1) / 2, nh = (h + 1) / 2;
    std::vector<float> next(nw * nh, -std::numeric_limits<float>::infinity());
    const std::vector<float>& prev = levels_.back();
    for (std::size_t j = 0; j < h; ++j)
      for (std::size_t i = 0; i < w; ++i) next[(j / 2) * nw + i / 2] = std::max(next[(j / 2) * nw + i / 2], prev[j * w + i]);
    levels_.push_back(std::move(next));
    level_width_.push_back(nw);
    level_height_.push_back(nh);
    w = nw, h = nh;
  }
}

double Heightfield::height_at(double u, double v) const {
  u = std::clamp(u, 0.0, static_cast<double>(width_ - 1));
  v = std::clamp(v, 0.0, static_cast<double>(height_ - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), width_ - 2), j = std::min(static_cast<std::size_t>(v), height_ - 2);
  const double fu = u - static_cast<double>(i), fv = v - static_cast<double>(j);
  return (1 - fu) * (1 - fv) * at(i, j) + fu * (1 - fv) * at(i + 1, j) + (1 - fu) * fv * at(i, j + 1) + fu * fv * at(i + 1, j + 1);
}

Vec3 Heightfield::normal_at(double u, double v) const {
  u = std::clamp(u, 0.0, static_cast<double>(width_ - 1));
  v = std::clamp(v, 0.0, static_cast<double>(height_ - 1));
  const std::size_t i = std::min(static_cast<std::size_t>(u), width_ - 2), j = std::min(static_cast<std::size_t>(v), height_ - 2);
  const double fu = u - static_cast<double>(i), fv = v - static_cast<double>(j);
  const Vec3 n = (1 - fu) * (1 - fv) * sample_normal(i, j) + fu * (1 - fv) * sample_normal(i + 1, j) +
                 (1 - fu) * fv * sample_normal(i, j + 1) + fu * fv * sample_normal(i + 1, j + 1);
  return n.normalized();
}

// The ray against the bilinear patch of cell (i, j): f(t) = z_ray(t) − z_patch(u(t), v(t)) is a
// quadratic in t; its first root in [t0, t1] is the hit.
bool Heightfield::intersect_cell(const Ray& ray, std::size_t i, std::size_t j, double t0, double t1, double& t) const {
  const double z00 = at(i, j), z10 = at(i + 1, j), z01 = at(i, j + 1), z11 = at(i + 1, j + 1);
  const double a = z10 - z00, b = z01 - z00, c = z00 - z10 - z01 + z11;
  const double u0 = ray.origin.x() / pitch_ - static_cast<double>(i), ut = ray.direction.x() / pitch_;
  const double v0 = ray.origin.y() / pitch_ - static_cast<double>(j), vt = ray.direction.y() / pitch_;
  const double A = -c * ut * vt;
  const double B = ray.direction.z() - a * ut - b * vt - c * (u0 * vt + v0 * ut);
  const double C = ray.origin.z() - z00 - a * u0 - b * v0 - c * u0 * v0;
  double roots[2];
  int n = 0;
  if (std::abs(A) < 1e-14 * (std::abs(B) + std::abs(C) + 1e-300)) {
    if (B != 0) roots[n++] = -C / B;
  } else {
    const double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      // Numerically stable pair of roots.
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      roots[n++] = q / A;
      if (q != 0) roots[n++] = C / q;
      if (n == 2 && roots[1] < roots[0]) std::swap(roots[0], roots[1]);
    }
  }
  const double slack = 1e-9 * (std::abs(t0) + std::abs(t1) + 1.0);
  for (int k = 0; k < n; ++k) {
    if (roots[k] >= t0 - slack && roots[k] <= t1 + slack) {
      t = std::clamp(roots[k], t0, t1);
      return true;
    }
  }
  return false;
}

std::optional<SurfaceHit> Heightfield::intersect(const Ray& ray, double t_min, double t_max) const {
  struct Node {
    std::uint32_t level, i, j;
    double t0, t1;
  };
  const double ox = ray.origin.x(), oy = ray.origin.y(), oz = ray.origin.z(), dz = ray.direction.z();
  const double inv_x = 1.0 / ray.direction.x(), inv_y = 1.0 / ray.direction.y();  // ±inf for axis-parallel rays
  // The t-range where the ray is over the xy box [x0, x1] × [y0, y1], clipped to [t_min, t_max].
  auto slab = [&](double x0, double x1, double y0, double y1, double& t0, double& t1) {
    t0 = t_min, t1 = t_max;
    if (ray.direction.x() == 0) {
      if (ox < x0 || ox > x1) return false;
    } else {
      const double a = (x0 - ox) * inv_x, b = (x1 - ox) * inv_x;
      t0 = std::max(t0, std::min(a, b));
      t1 = std::min(t1, std::max(a, b));
    }
    if (ray.direction.y() == 0) {
      if (oy < y0 || oy > y1) return false;
    } else {
      const double a = (y0 - oy) * inv_y, b = (y1 - oy) * inv_y;
      t0 = std::max(t0, std::min(a, b));
      t1 = std::min(t1, std::max(a, b));
    }
    return t0 <= t1;
  };
  // Whether the ray dips to the node's maximum height somewhere over [t0, t1] (z is linear in t).
  auto may_hit = [&](std::size_t level, std::size_t i, std::size_t j, double t0, double t1) {
    return std::min(oz + t0 * dz, oz + t1 * dz) <= levels_[level][j * level_width_[level] + i];
  };
  // Depth-first, nearest child first: at most 3 siblings wait per level, so this bound is safe.
  Node stack[4 * 64];
  std::size_t size = 0;
  const std::size_t top = levels_.size() - 1;
  {
    double t0, t1;
    if (!slab(0, extent_x(), 0, extent_y(), t0, t1) || !may_hit(top, 0, 0, t0, t1)) return std::nullopt;
    stack[size++] = {static_cast<std::uint32_t>(top), 0, 0, t0, t1};
  }
  while (size > 0) {
    const Node node = stack[--size];
    if (node.level == 0) {
      double t;
      if (intersect_cell(ray, node.i, node.j, node.t0, node.t1, t)) {
        const Vec3 p = ray.origin + t * ray.direction;
        return SurfaceHit{t, p, p.x() / pitch_, p.y() / pitch_};
      }
      continue;
    }
    const std::size_t child_level = node.level - 1, span = std::size_t(1) << child_level;
    Node children[4];
    int count = 0;
    for (std::size_t cj = 2 * node.j; cj < std::min<std::size_t>(2 * node.j + 2, level_height_[child_level]); ++cj)
      for (std::size_t ci = 2 * node.i; ci < std::min<std::size_t>(2 * node.i + 2, level_width_[child_level]); ++ci) {
        const double x0 = static_cast<double>(ci * span) * pitch_;
        const double x1 = static_cast<double>(std::min((ci + 1) * span, width_ - 1)) * pitch_;
        const double y0 = static_cast<double>(cj * span) * pitch_;
        const double y1 = static_cast<double>(std::min((cj + 1) * span, height_ - 1)) * pitch_;
        double t0, t1;
        if (slab(x0, x1, y0, y1, t0, t1) && may_hit(child_level, ci, cj, t0, t1))
          children[count++] = {static_cast<std::uint32_t>(child_level), static_cast<std::uint32_t>(ci),
                               static_cast<std::uint32_t>(cj), t0, t1};
      }
    for (int a = 1; a < count; ++a)  // insertion sort of at most four, farthest first
      for (int b = a; b > 0 && children[b - 1].t0 < children[b].t0; --b) std::swap(children[b - 1], children[b]);
    for (int k = 0; k < count; ++k) stack[size++] = children[k];
  }
  return std::nullopt;
}

}  // namespace spax
