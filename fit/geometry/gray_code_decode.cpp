#include "fit/geometry/gray_code_decode.hpp"

#include <cmath>

#include "spectral/error.hpp"
#include "spectral/parallel.hpp"

namespace spax {
namespace {

// +1: the pattern is lit here, −1: its inverse is, 0: not certain. A clipped side (variance ∞)
// is a lower bound: it wins when it exceeds the other side by the other's noise.
int bit_of(float p, float vp, float q, float vq, double k) {
  const bool clipped_p = std::isinf(vp), clipped_q = std::isinf(vq);
  if (clipped_p && clipped_q) return 0;
  const double d = static_cast<double>(p) - q;
  const double sigma = std::sqrt((clipped_p ? 0.0 : static_cast<double>(vp)) + (clipped_q ? 0.0 : static_cast<double>(vq)));
  if (std::abs(d) <= k * sigma) return 0;
  if (clipped_p && d < 0) return 0;  // a bound below the other side says nothing
  if (clipped_q && d > 0) return 0;
  return d > 0 ? 1 : -1;
}

}  // namespace

DecodedView decode_gray_code(const GrayCodePatterns& patterns, std::span<const PatternFrame> frames, const DecodeOptions& o) {
  if (frames.size() != patterns.count())
    throw InputError("Gray-code decoding: " + std::to_string(frames.size()) + " pattern frames for a set of " + std::to_string(patterns.count()));
  const std::size_t pixels = frames[0].value.size();
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].value.size() != pixels || frames[i].variance.size() != pixels)
      throw InputError("Gray-code decoding: pattern frame " + std::to_string(i) + " (" + patterns.pattern(i).name() + ") has a different size");
  DecodedView out;
  out.column.assign(pixels, -1), out.row.assign(pixels, -1), out.state.assign(pixels, kShadowed);
  const int cbits = patterns.column_bits(), rbits = patterns.row_bits();
  parallel_for(pixels, [&](std::size_t begin, std::size_t end) {
    for (std::size_t p = begin; p < end; ++p) {
      const float w = frames[0].value[p], b = frames[1].value[p];
      const double vw = std::isinf(frames[0].variance[p]) ? 0.0 : frames[0].variance[p], vb = frames[1].variance[p];
      const double contrast = static_cast<double>(w) - b;
      if (!(contrast > o.shadow_sigma * std::sqrt(vw + vb)) || !(contrast > o.min_contrast * w)) continue;  // shadowed
      std::uint32_t gray_col = 0, gray_row = 0;
      bool certain = true;
      for (int k = 0; k < cbits + rbits && certain; ++k) {
        const std::size_t i = 2 + 2 * static_cast<std::size_t>(k);
        const int bit = bit_of(frames[i].value[p], frames[i].variance[p], frames[i + 1].value[p], frames[i + 1].variance[p], o.bit_sigma);
        if (bit == 0) certain = false;
        const std::uint32_t one = bit > 0 ? 1u : 0u;
        if (k < cbits) gray_col = (gray_col << 1) | one;
        else gray_row = (gray_row << 1) | one;
      }
      if (!certain) {
        out.state[p] = kUncertainBit;
        continue;
      }
      const std::uint32_t col = gray_decode(gray_col), row = gray_decode(gray_row);
      if (col >= patterns.width() || row >= patterns.height()) {
        out.state[p] = kOutsideProjector;
        continue;
      }
      out.column[p] = static_cast<std::int32_t>(col), out.row[p] = static_cast<std::int32_t>(row), out.state[p] = kDecoded;
    }
  });
  for (std::uint8_t s : out.state) out.decoded += s == kDecoded;
  return out;
}

}  // namespace spax
