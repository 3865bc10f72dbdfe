// Decoding Gray-code structured light on HDR frames: a shadow mask from the white and black
// frames, each bit from a pattern and its inverse with a noise-aware threshold (REFERENCE.md §3):
// a pixel whose bits are not all certain is marked, never guessed.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "render/device/gray_code.hpp"

namespace spax {

// One HDR pattern frame: value and variance per camera pixel (variance ∞ where clipped).
struct PatternFrame {
  std::span<const float> value, variance;
};

struct DecodeOptions {
  double bit_sigma = 3;       // |P − P̄| must exceed this many σ of the difference
  double shadow_sigma = 5;    // white − black must exceed this many σ ...
  double min_contrast = 0.2;  // ... and this fraction of white (the projector's own light)
};

enum DecodeState : std::uint8_t { kDecoded = 0, kShadowed = 1, kUncertainBit = 2, kOutsideProjector = 3 };

struct DecodedView {
  std::vector<std::int32_t> column, row;  // projector pixel per camera pixel (−1 unless decoded)
  std::vector<std::uint8_t> state;        // DecodeState
  std::size_t decoded = 0;
};

// frames[i] is pattern i of `patterns` (white, black, then the bits with their inverses).
// InputError when the count or the sizes do not match.
DecodedView decode_gray_code(const GrayCodePatterns& patterns, std::span<const PatternFrame> frames, const DecodeOptions& options = {});

}  // namespace spax
