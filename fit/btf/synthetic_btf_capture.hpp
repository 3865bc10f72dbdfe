// A synthetic TAC7-like capture of a flat texel grid, straight into a sample store, for the BTF
// backend's tests and benchmark: 8 views (cameras at 5, 22.5, 45 and 67.5° on two turntable
// steps), 30 white LEDs on a Fibonacci spiral over 10–75° (band 0) and 4 LEDs at 45° behind
// each filter band (bands 1 …), every texel one of a few random Lambert + Ward materials with
// its own normal tilt; values noise-free.
#pragma once
#include <cstdint>
#include <vector>

#include "fit/samples/sample_store.hpp"
#include "fit/svbrdf/synthetic_texels.hpp"

namespace spax {

struct SyntheticBtfCapture {
  SampleStore store;
  std::vector<SyntheticTexel> texels;  // per texel, kd and ks per band
  WardFitSettings model;
  // The true sample value (π f cos θi) of texel t in band b.
  double value(std::size_t t, std::size_t band, const Eigen::Vector3d& wi, const Eigen::Vector3d& wo) const;
};

SyntheticBtfCapture synthetic_btf_capture(std::size_t width, std::size_t height, std::size_t filter_bands, std::uint64_t seed = 1);

}  // namespace spax
