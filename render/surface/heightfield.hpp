// Heightfield: heights in mm on a regular raster (sample (i, j) at x = i·pitch, y = j·pitch),
// the bilinear surface through them, smooth normals, and exact ray intersection accelerated by
// a max-mip hierarchy over the cells.
#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include "render/surface/ray.hpp"

namespace spax {

struct SurfaceHit {
  double t;
  Vec3 position;     // mm
  double u, v;       // continuous sample coordinates: x / pitch, y / pitch
};

class Heightfield {
public:
  Heightfield() = default;
  Heightfield(std::size_t width, std::size_t height, double pitch_mm, std::vector<float> heights_mm);

  std::size_t width() const { return width_; }
  std::size_t height() const { return height_; }
  double pitch() const { return pitch_; }
  double extent_x() const { return pitch_ * static_cast<double>(width_ - 1); }
  double extent_y() const { return pitch_ * static_cast<double>(height_ - 1); }
  float at(std::size_t i, std::size_t j) const { return heights_[j * width_ + i]; }
  const std::vector<float>& heights() const { return heights_; }
  double min_height() const { return min_; }
  double max_height() const { return max_; }

  // Bilinear height and smooth (bilinearly interpolated central-difference) normal at (u, v).
  double height_at(double u, double v) const;
  Vec3 normal_at(double u, double v) const;
  Vec3 sample_normal(std::size_t i, std::size_t j) const { return normals_[j * width_ + i]; }

  // Nearest intersection with the bilinear surface for t in [t_min, t_max].
  std::optional<SurfaceHit> intersect(const Ray& ray, double t_min, double t_max) const;
  // Whether anything blocks the ray for t in (t_min, t_max): shadows.
  bool occluded(const Ray& ray, double t_min, double t_max) const { return intersect(ray, t_min, t_max).has_value(); }

private:
  bool intersect_cell(const Ray& ray, std::size_t i, std::size_t j, double t0, double t1, double& t) const;
  std::size_t width_ = 0, height_ = 0;
  double pitch_ = 1;
  std::vector<float> heights_;
  std::vector<Vec3> normals_;
  double min_ = 0, max_ = 0;
  // levels_[L][j * w_L + i] = max height over the cells of node (i, j) at level L (level 0 = cells).
  std::vector<std::vector<float>> levels_;
  std::vector<std::size_t> level_width_, level_height_;
};

}  // namespace spax
