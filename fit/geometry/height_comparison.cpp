#include "fit/geometry/height_comparison.hpp"

#include <algorithm>
#include <cmath>

#include "spectral/error.hpp"
#include "spectral/median.hpp"

namespace spax {

HeightComparison compare_heights(const HeightRaster& r, const Heightfield& truth, int radius, double steep_slope) {
  HeightRaster resampled = r;
  auto truth_uv = [&](std::size_t x, std::size_t y) {
    return Eigen::Vector2d((r.origin_x_mm + static_cast<double>(x) * r.pitch_mm + 0.5 * truth.extent_x()) / truth.pitch(),
                           (r.origin_y_mm + static_cast<double>(y) * r.pitch_mm + 0.5 * truth.extent_y()) / truth.pitch());
  };
  for (std::size_t y = 0; y < r.height; ++y)
    for (std::size_t x = 0; x < r.width; ++x) {
      const Eigen::Vector2d uv = truth_uv(x, y);
      resampled.height_mm[y * r.width + x] = static_cast<float>(
          truth.height_at(std::clamp(uv.x(), 0.0, truth.width() - 1.0), std::clamp(uv.y(), 0.0, truth.height() - 1.0)));
    }
  const std::vector<float> normals = raster_normals(r, radius), truth_normals = raster_normals(resampled, radius);
  std::vector<double> abs_err, normal_err;
  double sum2 = 0;
  for (std::size_t y = 0; y < r.height; ++y)
    for (std::size_t x = 0; x < r.width; ++x) {
      const Eigen::Vector2d uv = truth_uv(x, y);
      if (uv.x() < 2 || uv.y() < 2 || uv.x() > truth.width() - 3.0 || uv.y() > truth.height() - 3.0) continue;
      const std::size_t i = y * r.width + x;
      if (r.confidence[i] < 0.5) continue;
      const Vec3 n = truth.normal_at(uv.x(), uv.y());
      if (std::hypot(n.x(), n.y()) / n.z() > steep_slope) continue;
      const double e = r.height_mm[i] - resampled.height_mm[i];
      sum2 += e * e, abs_err.push_back(std::abs(e));
      const Vec3 m(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]), t(truth_normals[3 * i], truth_normals[3 * i + 1], truth_normals[3 * i + 2]);
      normal_err.push_back(std::acos(std::clamp(m.dot(t), -1.0, 1.0)) * 180 / M_PI);
    }
  if (abs_err.empty()) throw InputError("height comparison: no confident cell lies over the truth");
  HeightComparison out;
  out.cells = abs_err.size();
  out.rmse_mm = std::sqrt(sum2 / static_cast<double>(out.cells));
  out.median_abs_mm = median(abs_err, NAN);
  out.median_normal_deg = median(normal_err, NAN);
  return out;
}

}  // namespace spax
