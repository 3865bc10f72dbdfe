// Which texels a point between texel centres shows, and with what weights: the texture filter
// of the renderer and the virtual scanner. (u, v) are in texel units: texel (x, y) at (x, y).
#pragma once
#include <cstddef>

namespace spax {

// Bilinear: the four texels around the point, weighted bilinearly (their responses, each with
// its own lobe, so the spectral fast path stays exact); Nearest: the nearest texel's.
enum class TextureFilter { Bilinear, Nearest };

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
