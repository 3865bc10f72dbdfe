#include "render/surface/heightfield.hpp"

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
  // Relative to the finite ends only: a vertical ray to a light at infinity has t1 = ∞, and an
  // infinite slack would take a root behind the origin for a hit.
  const double slack = 1e-9 * (std::abs(t0) + (std::isfinite(t1) ? std::abs(t1) : 0.0) + 1.0);
  for (int k = 0; k < n; ++k) {
    if (roots[k] >= t0 - slack && roots[k] <= t1 + slack) {
      t = std::clamp(roots[k], t0, t1);
      return true;
    }
  }
  return false;
}

// Walks the ray through the max-mip hierarchy (after Tevs, Ihrke & Seidel, I3D 2008): at each
// step the ray is in one node; if it stays above the node's maximum until it leaves the node,
// it jumps to the node's exit and climbs a level, otherwise it descends, and at level 0 it
// meets the cell's bilinear patch exactly.
std::optional<SurfaceHit> Heightfield::intersect(const Ray& ray, double t_min, double t_max) const {
  const double ox = ray.origin.x(), oy = ray.origin.y(), oz = ray.origin.z();
  const double dx = ray.direction.x(), dy = ray.direction.y(), dz = ray.direction.z();
  const double inv_x = 1.0 / dx, inv_y = 1.0 / dy;  // ±inf for axis-parallel rays
  const int step_x = dx > 0 ? 1 : (dx < 0 ? -1 : 0), step_y = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
  const std::size_t cells_x = width_ - 1, cells_y = height_ - 1;

  // Clip to the heightfield's box.
  double t = t_min, t_end = t_max;
  auto clip = [&](double o, double inv, double d, double hi) {
    if (d == 0) return o >= 0 && o <= hi;
    double a = (0 - o) * inv, b = (hi - o) * inv;
    if (a > b) std::swap(a, b);
    t = std::max(t, a), t_end = std::min(t_end, b);
    return true;
  };
  if (!clip(ox, inv_x, dx, extent_x()) || !clip(oy, inv_y, dy, extent_y()) || t > t_end) return std::nullopt;

  // The cell under the ray at t, ties broken by the direction of travel.
  auto cell_at = [&](double tt, double o, double d, double inv_pitch, std::size_t cells) -> long {
    const double c = (o + tt * d) * inv_pitch;
    long k = static_cast<long>(std::floor(c));
    if (c == std::floor(c) && d < 0) --k;
    return std::clamp<long>(k, 0, static_cast<long>(cells) - 1);
  };
  const double inv_pitch = 1.0 / pitch_;
  std::size_t level = levels_.size() - 1;
  long ci = cell_at(t, ox, dx, inv_pitch, cells_x), cj = cell_at(t, oy, dy, inv_pitch, cells_y);  // level-0 cell
  for (int guard = 0; guard < (1 << 26); ++guard) {
    const long span = 1L << level;
    const long ni = ci >> level, nj = cj >> level;
    // The node's extent in cells, and where the ray leaves it.
    const double x0 = static_cast<double>(ni * span) * pitch_, x1 = static_cast<double>(std::min<long>((ni + 1) * span, static_cast<long>(cells_x))) * pitch_;
    const double y0 = static_cast<double>(nj * span) * pitch_, y1 = static_cast<double>(std::min<long>((nj + 1) * span, static_cast<long>(cells_y))) * pitch_;
    const double tx = step_x > 0 ? (x1 - ox) * inv_x : step_x < 0 ? (x0 - ox) * inv_x : INFINITY;
    const double ty = step_y > 0 ? (y1 - oy) * inv_y : step_y < 0 ? (y0 - oy) * inv_y : INFINITY;
    const double t_exit = std::min({tx, ty, t_end});
    const float node_max = levels_[level][static_cast<std::size_t>(nj) * level_width_[level] + static_cast<std::size_t>(ni)];
    if (std::min(oz + t * dz, oz + t_exit * dz) > node_max) {
      // Above the whole node: jump to its exit, into the neighbouring node, and climb.
      if (t_exit >= t_end) return std::nullopt;
      if (tx <= ty) {
        ci = step_x > 0 ? (ni + 1) * span : ni * span - 1;
        if (ci < 0 || ci >= static_cast<long>(cells_x)) return std::nullopt;
        cj = cell_at(t_exit, oy, dy, inv_pitch, cells_y);
      } else {
        cj = step_y > 0 ? (nj + 1) * span : nj * span - 1;
        if (cj < 0 || cj >= static_cast<long>(cells_y)) return std::nullopt;
        ci = cell_at(t_exit, ox, dx, inv_pitch, cells_x);
      }
      t = t_exit;
      if (level + 1 < levels_.size()) ++level;
      continue;
    }
    if (level > 0) {
      --level;  // the same level-0 cell picks the child that holds the ray at t
      continue;
    }
    double hit_t;
    if (intersect_cell(ray, static_cast<std::size_t>(ci), static_cast<std::size_t>(cj), t, t_exit, hit_t)) {
      const Vec3 p = ray.origin + hit_t * ray.direction;
      return SurfaceHit{hit_t, p, p.x() / pitch_, p.y() / pitch_};
    }
    // Missed this cell: step to the next one at level 0.
    if (t_exit >= t_end) return std::nullopt;
    if (tx <= ty) {
      ci += step_x;
      if (ci < 0 || ci >= static_cast<long>(cells_x)) return std::nullopt;
      if (tx == ty) {
        cj += step_y;
        if (cj < 0 || cj >= static_cast<long>(cells_y)) return std::nullopt;
      }
    } else {
      cj += step_y;
      if (cj < 0 || cj >= static_cast<long>(cells_y)) return std::nullopt;
    }
    t = t_exit;
  }
  return std::nullopt;  // unreachable for finite rays: the guard only stops a runaway loop
}

}  // namespace spax
