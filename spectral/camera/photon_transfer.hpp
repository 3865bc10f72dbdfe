// Photon transfer: a linear sensor's gain (e⁻/DN) and read noise (e⁻) from the data itself,
// for captures whose manifest does not state them. Uses dark frames and exposure brackets.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace spax {

// One dark frame: the spread of its pixels about their mean is read noise and quantisation.
struct DarkSample {
  std::span<const std::uint16_t> dn;
};

// Two exposures of the same light, the same pixels: L − dL ≈ k (S − dS) with k = t_long / t_short.
// The residual r = (L − dL) − k (S − dS) has variance x/g + (1 + k²) c, where x = (L − dL) + k²(S − dS)
// (signal in DN) and c the dark variance in DN²: photon transfer without any uniform target.
struct BracketPair {
  std::span<const std::uint16_t> short_dn, long_dn;
  double ratio = 0;                  // t_long / t_short
  double short_dark = 0, long_dark = 0;  // dark levels (DN)
  double saturation_dn = 0;          // readings at or above this are not used
};

struct NoiseEstimate {
  double gain = 0;          // e⁻ per DN
  double read_noise = 0;    // e⁻ rms (quantisation removed)
  double dark_variance = 0; // DN², of the dark frames
  std::size_t pixels = 0;   // bracket pixels used
};

// InputError when there is too little to go on (no dark frame, or fewer than 1000 usable pixels
// over a useful signal range).
NoiseEstimate estimate_sensor_noise(std::span<const DarkSample> darks, std::span<const BracketPair> pairs);

}  // namespace spax
