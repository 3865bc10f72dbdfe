#include "render/material/texel_footprint.hpp"

#include <algorithm>
#include <cmath>

namespace spax {

TexelFootprint texel_footprint(double u, double v, std::size_t width, std::size_t height, TextureFilter filter) {
  TexelFootprint f;
  const double x = std::clamp(u, 0.0, static_cast<double>(width - 1)), y = std::clamp(v, 0.0, static_cast<double>(height - 1));
  if (filter == TextureFilter::Nearest) {
    f.texel[0] = static_cast<std::size_t>(std::lround(y)) * width + static_cast<std::size_t>(std::lround(x));
    f.weight[0] = 1, f.count = 1;
    return f;
  }
  const std::size_t x0 = static_cast<std::size_t>(x), y0 = static_cast<std::size_t>(y);
  const double fx = x - static_cast<double>(x0), fy = y - static_cast<double>(y0);
  const auto add = [&](std::size_t tx, std::size_t ty, double w) {
    if (w > 0) f.texel[f.count] = ty * width + tx, f.weight[f.count++] = w;
  };
  add(x0, y0, (1 - fx) * (1 - fy));
  add(x0 + 1, y0, fx * (1 - fy));  // fx > 0 only when x0 + 1 < width
  add(x0, y0 + 1, (1 - fx) * fy);
  add(x0 + 1, y0 + 1, fx * fy);
  return f;
}

}  // namespace spax
