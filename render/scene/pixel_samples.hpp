// Where in a pixel the renderer's rays go: N points stratified on a rows × columns grid of
// equal cells (rows the largest divisor of N not above √N), each jittered inside its cell by a
// hash of the pixel and the cell, so anti-aliasing is the same on every run and every thread
// count. N = 1 is the pixel's centre.
#pragma once
#include <cstddef>
#include <utility>

namespace spax {

// Sample s (< n) of pixel (px, py): its offset from the pixel's top left corner, in [0, 1)².
std::pair<double, double> pixel_sample(std::size_t px, std::size_t py, unsigned s, unsigned n);

}  // namespace spax
