// What a sample reads from a calibrated frame: the value at a projected image point, bilinear
// over the 2 × 2 pixels around it, with its variance; shared by the flat and the object stores.
#pragma once
#include <cmath>
#include <optional>

#include <Eigen/Core>

#include "fit/frames/capture_calibration.hpp"

namespace spax {

struct PixelValue {
  double value = 0, variance = 0;
};

// `pixel` in pixels, centres at +0.5. Nothing when one of the four pixels is off the image or
// flagged (flag 4, some exposures dropped and the rest merged, still counts as clean), or when
// the variance is not positive and finite.
inline std::optional<PixelValue> bilinear_pixel(const FramePixels& px, std::size_t width, std::size_t height, const Eigen::Vector2d& pixel) {
  const double x = pixel.x() - 0.5, y = pixel.y() - 0.5;
  const long x0 = static_cast<long>(std::floor(x)), y0 = static_cast<long>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= static_cast<long>(width) || y0 + 1 >= static_cast<long>(height)) return std::nullopt;
  const double fx = x - static_cast<double>(x0), fy = y - static_cast<double>(y0);
  PixelValue out;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const std::size_t q = static_cast<std::size_t>(y0 + j) * width + static_cast<std::size_t>(x0 + i);
      if (px.flags[q] != 0 && px.flags[q] != 4) return std::nullopt;
      const double w = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
      out.value += w * px.value[q], out.variance += w * w * px.variance[q];
    }
  if (!(out.variance > 0) || !std::isfinite(out.variance)) return std::nullopt;
  return out;
}

}  // namespace spax
