#include "fit/geometry/support_plane.hpp"

#include <algorithm>
#include <cmath>

namespace spax {

double support_height_mm(const std::vector<SurfacePoint>& points, double search_mm, double window_mm, std::size_t min_points) {
  // Counts in tenths of the window, then the window holding the most; the median there (a
  // coarse projector spreads a plane's points evenly over a stripe's depth, so no single level
  // stands out).
  const double bin = window_mm / 10;
  const std::size_t bins = static_cast<std::size_t>(std::ceil(2 * search_mm / bin));
  std::vector<std::size_t> count(bins, 0);
  for (const SurfacePoint& p : points) {
    const double z = p.position.z() + search_mm;
    if (z >= 0 && z < 2 * search_mm) ++count[std::min(bins - 1, static_cast<std::size_t>(z / bin))];
  }
  std::size_t best = 0, best_count = 0;
  for (std::size_t b = 0; b + 10 <= bins; ++b) {
    std::size_t n = 0;
    for (std::size_t k = b; k < b + 10; ++k) n += count[k];
    if (n > best_count) best = b, best_count = n;
  }
  if (best_count < min_points) return 0;
  const double low = static_cast<double>(best) * bin - search_mm, high = low + window_mm;
  std::vector<double> z;
  for (const SurfacePoint& p : points)
    if (p.position.z() >= low && p.position.z() < high) z.push_back(p.position.z());
  const auto mid = z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2);
  std::nth_element(z.begin(), mid, z.end());
  return *mid;
}

}  // namespace spax
