// Which texels a point between texel centres shows, and with what weights: the renderer's
// texture filter. Texel (x, y) sits on height sample (x, y), so (u, v) are texel units.
#pragma once
#include <cstddef>

#include "render/scene/renderer.hpp"

namespace spax {

struct TexelFootprint {
  std::size_t texel[4];  // texel-major indices y · width + x
  double weight[4];      // sum to 1
  int count = 0;
};

// Nearest: the one texel nearest (u, v). Bilinear: the (up to) four texels around (u, v) with
// weights (1 − fx)(1 − fy), fx(1 − fy), (1 − fx)fy, fx fy; outside the grid (u, v) is clamped to
// it, and texels of zero weight are left out.
TexelFootprint texel_footprint(double u, double v, std::size_t width, std::size_t height, TextureFilter filter);

}  // namespace spax
